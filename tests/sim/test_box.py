"""Tests of the Lees-Edwards box (docs/model.md §2)."""

import math

import numpy as np
import pytest

from polysusp.errors import UserError
from polysusp.sim.box import box_length, le_offset, min_image, wrap_positions


def test_le_offset_range_and_value():
    assert le_offset(0.0, 10.0, 10.0) == 0.0
    assert le_offset(0.25, 10.0, 10.0) == pytest.approx(2.5)
    assert le_offset(1.25, 10.0, 8.0) == pytest.approx(0.0)  # 10 mod 10
    assert le_offset(1.3, 10.0, 8.0) == pytest.approx(0.4)
    assert le_offset(-0.1, 10.0, 10.0) == pytest.approx(9.0)
    for g in np.linspace(-7, 7, 101):
        s = le_offset(g, 9.3, 7.1)
        assert 0.0 <= s < 9.3
        assert math.isclose(math.remainder(s - g * 7.1, 9.3), 0.0, abs_tol=1e-9)


def test_min_image_no_crossing():
    dx, dy, dz, k = min_image(1.0, 2.0, -3.0, 10.0, 10.0, 10.0, 3.3)
    assert (dx, dy, dz, k) == (1.0, 2.0, -3.0, 0)
    dx, dy, dz, k = min_image(9.0, 1.0, -9.5, 10.0, 10.0, 10.0, 3.3)
    assert (dx, dy, dz, k) == pytest.approx((-1.0, 1.0, 0.5, 0))


@pytest.mark.parametrize("strain", [0.0, 0.13, 0.5, 0.77, 3.9])
def test_min_image_across_y_boundary_is_true_nearest_image(strain):
    """Against an explicit search over the lattice of sheared images of particle j."""
    rng = np.random.default_rng(3)
    Lx, Ly, Lz = 9.0, 7.0, 8.0
    s = le_offset(strain, Lx, Ly)
    for _ in range(300):
        xi, xj = rng.random(3) * (Lx, Ly, Lz), rng.random(3) * (Lx, Ly, Lz)
        dx, dy, dz, k = min_image(*(xj - xi), Lx, Ly, Lz, s)
        best = None
        for m in (-1, 0, 1):  # image of j displaced by m*Ly in y and m*s in x
            for p in range(-2, 3):
                for q in (-1, 0, 1):
                    d = xj + (p * Lx + m * s, m * Ly, q * Lz) - xi
                    r = np.linalg.norm(d)
                    if best is None or r < best[0]:
                        best = (r, d, m)
        r, d, m = best
        if r < 0.45 * min(Lx, Ly, Lz):  # unique nearest image
            assert np.allclose((dx, dy, dz), d, atol=1e-12)
            assert k == m


def test_min_image_relative_velocity_of_image():
    """The image of j at k*Ly moves with U_j + k*Ly e_x: dU = V_j - V_i + dy e_x (2.3)."""
    rng = np.random.default_rng(5)
    L = 10.0
    s = le_offset(0.37, L, L)
    for _ in range(200):
        xi, xj = rng.random(3) * L, rng.random(3) * L
        Vi, Vj = rng.normal(size=3), rng.normal(size=3)
        _, dy, _, k = min_image(*(xj - xi), L, L, L, s)
        Ui = Vi + np.array([xi[1], 0, 0])
        Uj = Vj + np.array([xj[1], 0, 0])
        dU = Uj - Ui + np.array([k * L, 0, 0])
        assert np.allclose(dU, Vj - Vi + np.array([dy, 0, 0]), atol=1e-12)


def test_wrap_positions_rule_and_invariance_of_separations():
    rng = np.random.default_rng(7)
    Lx, Ly, Lz = 9.0, 7.0, 8.0
    s = le_offset(0.61, Lx, Ly)
    x0 = rng.random((200, 3)) * (Lx, Ly, Lz)
    x = x0 + rng.normal(scale=3.0, size=x0.shape)  # some cross the walls, a few twice
    moved = x.copy()
    wrap_positions(x, Lx, Ly, Lz, s)
    assert np.all(x >= 0) and np.all(x < (Lx, Ly, Lz))
    # each particle moved by an integer lattice vector of the sheared lattice
    m = np.round((moved[:, 1] - x[:, 1]) / Ly)
    assert np.allclose(moved[:, 1] - x[:, 1], m * Ly)
    ex = moved[:, 0] - x[:, 0] - m * s
    assert np.allclose(ex / Lx, np.round(ex / Lx), atol=1e-12)
    # separations after wrapping equal the minimum image of the unwrapped ones
    for i, j in [(0, 1), (5, 17), (33, 150), (2, 199)]:
        a = min_image(*(moved[j] - moved[i]), Lx, Ly, Lz, s)[:3]
        b = min_image(*(x[j] - x[i]), Lx, Ly, Lz, s)[:3]
        assert np.allclose(a, b, atol=1e-9)


def test_wrap_positions_single_crossings_follow_model_rule():
    L, s = 10.0, 2.5
    x = np.array([[1.0, 10.2, 3.0], [9.0, -0.3, -0.5], [-1e-17, 5.0, 10.0]])
    wrap_positions(x, L, L, L, s)
    assert x[0] == pytest.approx([8.5, 0.2, 3.0])  # y>=Ly: y-=Ly, x-=s -> -1.5 mod 10
    assert x[1] == pytest.approx([1.5, 9.7, 9.5])  # y<0: y+=Ly, x+=s -> 11.5 mod 10
    assert x[2, 0] == 0.0 and x[2, 2] == 0.0


def test_box_length():
    a = np.ones(100)
    L = box_length(a, 0.5)
    assert L**3 * 0.5 == pytest.approx(100 * 4 * math.pi / 3)
    # the static-check configuration: 147 of radius 1 and 53 of 1.4 at phi 0.45, L = 13.9626
    a = np.r_[np.ones(147), np.full(53, 1.4)]
    assert box_length(a, 0.45) == pytest.approx(13.9626, abs=2e-4)
    with pytest.raises(UserError):
        box_length(a, 1.2)
    with pytest.raises(UserError):
        box_length(-a, 0.4)


def test_box_length_is_the_solid_volume_of_psd_moments():
    """The box holds exactly the volume polysusp.psd.moments.solid_volume gives (the same
    function computes phi_actual of a run file), bit for bit."""
    from polysusp.psd.moments import solid_volume

    rng = np.random.default_rng(5)
    for a in (np.ones(200), np.r_[np.ones(147), np.full(53, 1.4)], rng.lognormal(0, 0.3, 500)):
        for phi in (0.4, 0.58, 0.6):
            assert box_length(a, phi) == (solid_volume(a) / phi) ** (1.0 / 3.0)


def test_pair_separations_matches_min_image():
    from polysusp.sim.box import pair_separations

    rng = np.random.default_rng(2)
    L = (9.0, 7.0, 8.0)
    x = rng.random((40, 3)) * L
    pi = rng.integers(0, 40, 100)
    pj = rng.integers(0, 40, 100)
    d, k = pair_separations(x, pi, pj, *L, 2.2)
    for p in range(100):
        ref = min_image(*(x[pj[p]] - x[pi[p]]), *L, 2.2)
        assert tuple(d[p]) == ref[:3] and k[p] == ref[3]
