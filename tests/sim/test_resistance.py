"""Assembled pair blocks: symmetry, definiteness, null space, frame invariance (docs/model.md §3.10, 11.2)."""

import numpy as np
import pytest

from polysusp.sim.geometry import CONTACT, LUB
from polysusp.sim.resistance import assemble
from polysusp.sim.solver import (
    block_inverses,
    matvec,
    matvec_parallel,
    pcg,
    solve_direct,
    to_sparse,
)

from .conftest import random_resistance_system


def _two_sphere_system(ai, aj, n, kind=LUB, lam_one=True, sd=0.0, gap=None):
    """Assemble one pair; with lam_one the gap is chosen so that Lambda_X = 1 is not needed:
    we pass the gap directly and read the blocks."""
    a = np.array([ai, aj], float)
    s = ai + aj
    n = np.asarray(n, float) / np.linalg.norm(n)
    h = 0.01 if gap is None else gap
    r = s + h
    pi, pj = np.array([0]), np.array([1])
    kinds = np.array([kind])
    nvec = n[None, :].copy()
    dvec = (r * n)[None, :].copy()
    gaps = np.array([h])
    xi = np.zeros((1, 3))
    D = np.zeros((2, 6, 6))
    C = np.zeros((1, 8))
    b = np.zeros((2, 6))
    active = np.zeros(1, dtype=np.int64)
    na = assemble(a, pi, pj, kinds, nvec, dvec, gaps, xi, 1e-3, True, sd, 8.0, np.log(1e3),
                  2000.0, 1000.0, D, C, b, active)
    R = to_sparse(D, C, pi, pj, active, na).toarray()
    return R, b.ravel(), s, n


RADII = [(1.0, 1.0), (1.0, 2.0), (1.0, 4.0), (2.0, 1.0)]


@pytest.mark.parametrize("ai,aj", RADII)
def test_pair_block_symmetric_psd_with_null_space_7(ai, aj):
    rng = np.random.default_rng(1)
    R, _, _s, _n = _two_sphere_system(ai, aj, rng.normal(size=3))
    assert np.allclose(R, R.T, atol=1e-13)
    ev = np.linalg.eigvalsh(R)
    assert ev.min() > -1e-12 * ev.max()
    assert np.sum(ev < 1e-10 * ev.max()) == 7


@pytest.mark.parametrize("ai,aj", RADII)
def test_rigid_motions_are_annihilated_and_strain_forcing_is_minus_affine_resistance(ai, aj):
    rng = np.random.default_rng(2)
    R, b, s, n = _two_sphere_system(ai, aj, rng.normal(size=3), gap=1e-12)
    c = rng.normal(size=3)
    trans = np.concatenate([c, np.zeros(3), c, np.zeros(3)])
    assert np.abs(R @ trans).max() < 1e-9 * np.abs(R).max()
    w = rng.normal(size=3)
    rot = np.concatenate([np.zeros(3), w, np.cross(w, s * n), w])
    assert np.abs(R @ rot).max() < 1e-9 * np.abs(R).max()
    # frame invariance (3.6): b = -R (U_inf(x_i), Om_inf, U_inf(x_i + s n), Om_inf)
    om = np.array([0, 0, -0.5])
    xi_ = np.array([0.3, 0.7, -0.2])
    xj_ = xi_ + s * n
    u = lambda p: np.array([p[1], 0.0, 0.0])
    aff = np.concatenate([u(xi_), om, u(xj_), om])
    np.testing.assert_allclose(b, -R @ aff, atol=1e-8 * np.abs(b).max())


def test_affine_sign_check_pushes_apart_on_compressional_axis():
    _R, b, _s, n = _two_sphere_system(1.0, 1.0, [1.0, -1.0, 0.0])
    F_i = b[:3]
    assert np.dot(F_i, n) < 0  # pushes i away from j


def test_pcg_matches_direct_and_matvec_matches_dense():
    rng = np.random.default_rng(3)
    N = 12
    D, C, pi, pj, active, na, b = random_resistance_system(rng, N, 30, spread=3, contact_every=5,
                                                           beta_n=8.0, kn=2000.0, kt=1000.0)
    R = to_sparse(D, C, pi, pj, active, na).toarray()
    y = rng.normal(size=(N, 6))
    out = np.zeros((N, 6))
    matvec(D, C, pi, pj, active, na, y, out)
    np.testing.assert_allclose(out.ravel(), R @ y.ravel(), rtol=1e-12, atol=1e-12)
    out2 = np.zeros((N, 6))
    matvec_parallel(D, C, pi, pj, active, na, y, out2, np.zeros((2, N, 6)))
    np.testing.assert_allclose(out2, out, rtol=1e-12, atol=1e-12)
    Dinv = np.zeros_like(D)
    assert block_inverses(D, Dinv) == -1
    ysol = np.zeros((N, 6))
    work = [np.zeros((N, 6)) for _ in range(4)]
    it, res = pcg(D, C, pi, pj, active, na, np.zeros((1, N, 6)), Dinv, b, ysol,
                  1e-12, 5000, *work)
    assert it > 0 and res < 1e-12
    ypar = np.zeros((N, 6))
    pcg(D, C, pi, pj, active, na, np.zeros((2, N, 6)), Dinv, b, ypar, 1e-12, 5000,
        *work)
    np.testing.assert_allclose(ypar, ysol, atol=1e-10)
    np.testing.assert_allclose(ysol, solve_direct(D, C, pi, pj, active, na, b), atol=1e-9)
    assert np.all(np.linalg.eigvalsh(R) > 0)


def _contact_pair(ai, aj, n, xi, h_spring, mu=0.2, overlap=0.01, kn=2000.0, kt=1000.0):
    """R (12x12) and b (12,) of one contact pair assembled with the given implicit step."""
    a = np.array([ai, aj], float)
    s = ai + aj
    n = np.asarray(n, float) / np.linalg.norm(n)
    D = np.zeros((2, 6, 6))
    C = np.zeros((1, 8))
    b = np.zeros((2, 6))
    active = np.zeros(1, dtype=np.int64)
    na = assemble(a, np.array([0]), np.array([1]), np.array([CONTACT]), n[None, :].copy(),
                  ((s - overlap) * n)[None, :].copy(), np.array([-overlap]),
                  np.asarray(xi, float)[None, :].copy(), 1e-3, True, 0.0, 8.0, np.log(1e3),
                  kn, kt, D, C, b, active, h_spring, mu)
    return to_sparse(D, C, np.array([0]), np.array([1]), active, na).toarray(), b.ravel(), s, n


def _slip(y, s, n, ai, aj, dy):
    """Contact-point slip rate of contact.increment_stretch for velocities y (12,)."""
    from polysusp.sim.contact import increment_stretch

    out = np.zeros((1, 3))
    increment_stretch(out, np.zeros((1, 3)), np.array([1], np.uint8), np.array([0]),
                      np.array([1]), np.array([ai, aj]), n[None, :], np.array([[0.0, dy, 0.0]]),
                      y.reshape(2, 6)[:, :3].copy(), y.reshape(2, 6)[:, 3:].copy(), 1.0)
    return out[0]


@pytest.mark.parametrize("ai,aj", RADII)
def test_implicit_springs_add_the_slip_dissipation_and_the_affine_spring_rate(ai, aj):
    """R(h) - R(0) is the quadratic form h kt abar |u|^2 of the slip u of increment_stretch,
    b(h) - b(0) the force h kt abar u_inf (and its contact-point torques) of the affine slip."""
    rng = np.random.default_rng(7)
    n = rng.normal(size=3)
    h, kt, mu = 1e-3, 1000.0, 0.2
    R0, b0, s, nn = _contact_pair(ai, aj, n, [0.0, 0.0, 0.0], 0.0, kt=kt)
    R1, b1, _, _ = _contact_pair(ai, aj, n, [0.0, 0.0, 0.0], h, kt=kt)
    k = h * kt * 0.5 * s
    dy = (s - 0.01) * nn[1]
    for _ in range(5):
        y = rng.normal(size=12)
        u = _slip(y, s, nn, ai, aj, 0.0)  # non-affine part only: dy = 0 and no Omega_inf
        u_rot_inf = _slip(np.zeros(12), s, nn, ai, aj, 0.0)
        u -= u_rot_inf
        assert y @ (R1 - R0) @ y == pytest.approx(k * u @ u, rel=1e-10)
    u_inf = _slip(np.zeros(12), s, nn, ai, aj, dy)
    f = k * u_inf
    expect = np.concatenate([f, ai * np.cross(nn, f), -f, aj * np.cross(nn, f)])
    np.testing.assert_allclose(b1 - b0, expect, atol=1e-12 * max(1.0, np.abs(b0).max()))


def test_implicit_springs_leave_sliding_contacts_and_frictionless_runs_alone():
    n = [0.3, -1.0, 0.4]
    # |kt abar xi| = 1000 * 1 * 0.01 = 10 > mu kn abar overlap = 0.2 * 2000 * 0.01 = 4: sliding
    for xi, mu in (([0.0, 0.0, 0.01], 0.2), ([0.0, 0.0, 0.0], 0.0)):
        R0, b0, _, _ = _contact_pair(1.0, 1.0, n, xi, 0.0, mu=mu)
        R1, b1, _, _ = _contact_pair(1.0, 1.0, n, xi, 1e-3, mu=mu)
        np.testing.assert_array_equal(R1, R0)
        np.testing.assert_array_equal(b1, b0)
