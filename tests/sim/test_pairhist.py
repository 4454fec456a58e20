"""Pair histograms in the flow-gradient plane (polysusp.sim.pairhist)."""

from __future__ import annotations

import numpy as np
import pytest

from polysusp.sim.pairhist import NotComputedError, PairHistogram


def brute_counts(x, a, box, s_le, h: PairHistogram):
    """Reference counts with plain numpy (all ordered pairs, LE minimum image)."""
    cls = h.classify(a)
    counts = np.zeros_like(h.counts)
    lx, ly, lz = box
    for i in range(len(a)):
        for j in range(len(a)):
            if i == j or cls[i] < cls[j]:
                continue
            d = x[j] - x[i]
            if d[1] > ly / 2:
                d[1] -= ly
                d[0] -= s_le
            elif d[1] < -ly / 2:
                d[1] += ly
                d[0] += s_le
            d[0] -= lx * np.floor(d[0] / lx + 0.5)
            d[2] -= lz * np.floor(d[2] / lz + 0.5)
            if abs(d[2]) >= h.a_unit:
                continue
            u, v = d[:2] / h.a_unit
            edges = np.linspace(-h.r_max, h.r_max, h.bins + 1)
            bx, by = np.searchsorted(edges, u, "right") - 1, np.searchsorted(edges, v, "right") - 1
            if 0 <= bx < h.bins and 0 <= by < h.bins:
                counts[h._pair_of[cls[i], cls[j]], bx, by] += 1
    return counts


def test_matches_brute_force_with_lees_edwards_offset():
    rng = np.random.default_rng(0)
    n, box = 60, (9.0, 8.0, 7.0)
    a = np.where(rng.random(n) < 0.5, 0.7, 1.4)
    x = rng.random((n, 3)) * box
    h = PairHistogram.for_radii(a, box, r_max=4.0, bin_width=0.25)
    assert h.names == ["ss", "ls", "ll"] and h.a_unit == 0.7
    for s_le in (0.0, 3.3):
        h.reset()
        h.compute(x, a, box, s_le)
        np.testing.assert_array_equal(h.counts, brute_counts(x, a, box, s_le, h))
    assert h.counts.sum() > 0


def test_single_pair_lands_in_expected_cells_across_boundary():
    box = (10.0, 10.0, 10.0)
    a = np.array([1.0, 2.0])
    # large particle 1 sits just above the top of the box relative to 0: image across y
    x = np.array([[5.0, 9.5, 5.0], [2.0, 0.5, 5.2]])
    s_le = 2.0
    h = PairHistogram([1.5], a_unit=1.0, r_max=5.0, bins=10)
    h.compute(x, a, box, s_le)
    # separation small(0) -> large(1): dy = 1.0, dx = 2 - 5 + s_le = -1; large is the reference:
    # partner small at -(dx, dy) = (1, -1)
    ls = h.counts[h.names.index("ls")]
    assert ls.sum() == 1 and h.counts.sum() == 1
    assert ls[6, 4] == 1  # bins of width 1 from -5: u=1 -> 6, v=-1 -> 4


def test_slab_excludes_out_of_plane_pairs():
    box = (10.0, 10.0, 10.0)
    a = np.ones(2)
    h = PairHistogram([], a_unit=1.0, r_max=4.0, bins=8)
    h.compute(np.array([[5.0, 5.0, 5.0], [6.0, 5.0, 6.01]]), a, box)
    assert h.counts.sum() == 0
    h.compute(np.array([[5.0, 5.0, 5.0], [6.0, 5.0, 5.99]]), a, box)
    assert h.counts.sum() == 2  # both references, mono counts each unordered pair twice


def test_ideal_gas_gives_g_equal_one():
    rng = np.random.default_rng(5)
    n, L = 300, 12.0
    a = np.where(np.arange(n) < 200, 0.5, 1.0)
    h = PairHistogram.for_radii(a, (L, L, L), r_max=4.0, bin_width=1.0)
    for _ in range(40):
        h.compute(rng.random((n, 3)) * L, a, (L, L, L), s_le=rng.random() * L)
    g = h.g
    for p, name in enumerate(h.names):
        expected = h.norm[p] / h.bins**2
        rel_err = 1 / np.sqrt(expected)
        assert abs(g[p].mean() - 1) < 4 * rel_err / h.bins, name
        assert np.all(np.abs(g[p] - 1) < 6 * rel_err), name
    ds = h.result()
    np.testing.assert_allclose(ds.pair_hist.values / ds.pair_norm.values[:, None, None], g)
    np.testing.assert_allclose(ds.pair_norm.values,
                               h.n_frames * ds.pair_n_ref * ds.pair_partner_density
                               * h.bin_area * h.slab_thickness)
    assert list(ds.pair_n_ref.values) == [200, 100, 100]


def test_result_before_compute_raises():
    h = PairHistogram([], a_unit=1.0)
    with pytest.raises(NotComputedError, match="compute"):
        h.result()
    with pytest.raises(NotComputedError):
        _ = h.g


def test_classification_of_radius_sets():
    box = (40.0, 40.0, 40.0)
    mono = PairHistogram.for_radii(np.ones(10), box)
    assert mono.names == ["ss"] and mono.r_max == 8.0
    bi = PairHistogram.for_radii(np.r_[np.full(5, 0.5), np.full(5, 2.0)], box)
    assert bi.names == ["ss", "ls", "ll"] and bi.a_unit == 0.5 and bi.r_max == 15.0
    assert list(bi.classify([0.5, 2.0])) == [0, 1]
    poly = PairHistogram.for_radii(np.linspace(0.6, 1.5, 10), box)
    assert poly.names == ["ss", "ls", "ll"]
    np.testing.assert_allclose(poly.a_unit, 0.8)
    small_box = PairHistogram.for_radii(np.ones(10), (6.0, 6.0, 6.0))
    assert small_box.r_max <= 3.0
    three = PairHistogram([1.0, 2.0], a_unit=0.5)
    assert three.names == ["c0c0", "c1c0", "c1c1", "c2c0", "c2c1", "c2c2"]


def test_state_round_trip():
    rng = np.random.default_rng(2)
    a = np.r_[np.ones(20), 2 * np.ones(10)]
    box = (10.0, 10.0, 10.0)
    h = PairHistogram.for_radii(a, box, r_max=4.0)
    h.compute(rng.random((30, 3)) * 10, a, box)
    h2 = PairHistogram.for_radii(a, box, r_max=4.0)
    h2.set_state(h.get_state())
    assert h2.result().identical(h.result())
