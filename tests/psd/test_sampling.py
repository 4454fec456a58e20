"""Sampling of discrete radius sets: truncation, resolution, fit, reproducibility."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from polysusp.errors import UserError
from polysusp.psd import moments, sample_psd, sampling
from polysusp.psd.distributions import distribution


def test_reproducible_bit_for_bit():
    a = sample_psd("lognormal", 0.2, n=300, candidates=200, seed=7)
    b = sample_psd("lognormal", 0.2, n=300, candidates=200, seed=7)
    c = sample_psd("lognormal", 0.2, n=300, candidates=200, seed=8)
    assert np.array_equal(a.radius.values, b.radius.values)
    assert a.attrs["candidate_index"] == b.attrs["candidate_index"]
    assert not np.array_equal(a.radius.values, c.radius.values)


def test_chunking_does_not_change_result(monkeypatch):
    ref = sample_psd("normal", 0.15, n=100, candidates=300, seed=3)
    monkeypatch.setattr(sampling, "CHUNK_VALUES", 700)  # 7 candidates per chunk
    ds = sample_psd("normal", 0.15, n=100, candidates=300, seed=3)
    assert np.array_equal(ref.radius.values, ds.radius.values)
    assert ref.attrs["candidate_index"] == ds.attrs["candidate_index"]


def test_kept_candidate_is_the_least_error_one():
    grid = sampling.make_grid("normal", 0.2)
    rng = np.random.default_rng(11)
    k = sampling.draw_indices(rng, grid, 50, 200)
    err = sampling.fit_errors(k, grid)
    ds = sample_psd("normal", 0.2, n=200, candidates=50, seed=11)
    assert ds.attrs["candidate_index"] == int(np.argmin(err))
    assert np.array_equal(ds.radius.values, grid.radii(k[np.argmin(err)]))
    assert ds.attrs["fit_error"] == pytest.approx(err.min())
    # the error is the bin-width weighted squared density difference
    h = sampling.histogram(ds.radius.values, grid)
    assert ds.attrs["fit_error"] == pytest.approx(np.sum(grid.widths * (h - grid.prob / grid.widths) ** 2))


@pytest.mark.parametrize("family,alpha", [("normal", 0.05), ("normal", 0.2), ("lognormal", 0.3)])
def test_truncation_and_resolution(family, alpha):
    ds = sample_psd(family, alpha, n=1000, candidates=200, seed=1)
    r = ds.radius.values
    assert ds.radius.dims == ("particle",) and r.shape == (1000,)
    assert r.max() / r.min() <= 4.0 + 1e-12
    assert np.allclose(r * 100, np.rint(r * 100), atol=1e-9)        # resolved to 0.01
    assert np.all(r >= ds.attrs["window_lo"] - 0.005) and np.all(r <= ds.attrs["window_hi"] + 0.005)
    m = moments(r)
    assert ds.attrs["alpha"] == pytest.approx(m["alpha"]) and ds.attrs["mean"] == pytest.approx(m["mean"])
    assert abs(m["mean"] - 1) < 0.01 and abs(m["alpha"] - alpha) < 0.15 * alpha
    assert ds.attrs["fit_error"] <= ds.attrs["fit_error_median"]


def test_windows():
    assert sampling.truncation_window(distribution("normal", 0.2)) == pytest.approx((0.4, 1.6))
    lo, hi = sampling.truncation_window(distribution("lognormal", 0.3))
    assert hi / lo == pytest.approx(4.0) and np.sqrt(lo * hi) == pytest.approx(np.exp(-np.log(1.09) / 2))


def test_paper_fraction_within_04_16():
    """Paper: > 96 % of radii within 0.4 <= a <= 1.6 at the largest alpha of each family."""
    for family, alpha in (("normal", 0.2), ("lognormal", 0.3)):
        ds = sample_psd(family, alpha, n=1000, candidates=300, seed=2)
        assert ds.attrs["fraction_in_0.4_1.6"] > 0.96


def test_expected_histogram_matches_bin_probabilities():
    """Averaged over many candidates the histogram equals the bin probabilities (no bias)."""
    grid = sampling.make_grid("lognormal", 0.25)
    k = sampling.draw_indices(np.random.default_rng(5), grid, 400, 1000)
    j = (k - grid.k_lo) // grid.per_bin
    freq = np.bincount(j.ravel(), minlength=grid.n_bins) / k.size
    assert grid.prob.sum() == pytest.approx(1.0)
    assert np.allclose(freq, grid.prob, atol=5 * np.sqrt(grid.prob / k.size) + 1e-6)


def test_n2000():
    ds = sample_psd("normal", 0.2, n=2000, candidates=20, seed=0)
    assert ds.sizes["particle"] == 2000 and ds.attrs["case"] == "normal_a0.20_N2000"


@pytest.mark.parametrize("kwargs", [
    {"family": "normal", "alpha": 0.3}, {"family": "lognormal", "alpha": 0.4},
    {"family": "normal", "alpha": 0.0}, {"family": "normal", "alpha": -0.1},
    {"family": "normal", "alpha": 0.1, "n": 1}, {"family": "weibull", "alpha": 0.1},
    {"family": "normal", "alpha": 0.1, "candidates": 0},
])
def test_bad_input(kwargs):
    with pytest.raises(UserError):
        sample_psd(**{"candidates": 5, **kwargs})


def test_largest_alpha_boundaries():
    """2 % truncated mass: normal up to alpha = 0.258, log-normal up to 0.305."""
    sampling.make_grid("normal", 0.25)
    sampling.make_grid("lognormal", 0.30)
    for family, alpha in (("normal", 0.26), ("lognormal", 0.31)):
        with pytest.raises(UserError, match="too large"):
            sampling.make_grid(family, alpha)


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(["normal", "lognormal"]), st.floats(0.02, 0.25), st.integers(0, 2**32 - 1),
       st.integers(2, 300))
def test_properties(family, alpha, seed, n):
    ds = sample_psd(family, alpha, n=n, candidates=3, seed=seed)
    r = ds.radius.values
    assert r.shape == (n,) and r.max() / r.min() <= 4.0 + 1e-12
    assert np.allclose(r * 100, np.rint(r * 100), atol=1e-9)
    assert 0 <= ds.attrs["candidate_index"] < 3
    assert np.array_equal(r, sample_psd(family, alpha, n=n, candidates=3, seed=seed).radius.values)
