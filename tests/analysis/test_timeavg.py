"""Batch-means errors against the exact standard error of the mean of an AR(1) series."""

import numpy as np
import pytest

from polysusp.analysis.timeavg import ar1_sem, block_average, blocks, pooled_stats
from polysusp.errors import UserError


def _ar1(rng, n, rho):
    e = rng.standard_normal(n) * np.sqrt(1 - rho**2)
    x = np.empty(n)
    x[0] = rng.standard_normal()
    for i in range(1, n):
        x[i] = rho * x[i - 1] + e[i]
    return x


def test_ar1_sem_limits():
    assert ar1_sem(2.0, 0.0, 100) == pytest.approx(0.2)
    # large n: sigma * sqrt((1 + rho) / (1 - rho) / n)
    assert ar1_sem(1.0, 0.9, 10**5) == pytest.approx(np.sqrt(19 / 1e5), rel=1e-3)


def test_block_error_matches_analytic_sem_of_correlated_series():
    """AR(1), rho = 0.9 (tau_int ~ 9.5 samples), 2800 samples in 28 blocks of 100:
    the batch-means error agrees with the exact SEM (RMS over realisations within 10 %,
    coverage of the 1-sigma interval close to 68 %)."""
    rng = np.random.default_rng(0)
    rho, n, sigma = 0.9, 2800, 1.0
    strain = np.arange(n) * 0.01 + 2.0
    exact = ar1_sem(sigma, rho, n)
    errs, hits = [], 0
    for _ in range(300):
        x = _ar1(rng, n, rho)
        st = block_average(x, strain, transient=2.0, block_strain=1.0)
        errs.append(st.err)
        hits += abs(st.mean) < st.err
    assert st.n_blocks == 28
    rms = np.sqrt(np.mean(np.square(errs)))
    assert rms == pytest.approx(exact, rel=0.10)
    assert 0.58 < hits / 300 < 0.78
    # the naive (uncorrelated) error would be ~4.4x too small: the test can fail
    assert np.std(x) / np.sqrt(n) < 0.4 * exact


def test_transient_is_dropped_and_short_runs_shrink_blocks():
    strain = np.arange(0, 301) * 0.01  # 0 .. 3 strain
    x = np.where(strain < 1.0, 100.0, 1.0) + 0 * strain
    st = block_average(x, strain, transient=1.0, block_strain=1.0, min_blocks=4)
    assert st.mean == pytest.approx(1.0)
    assert st.n_blocks == 4  # 2 strain of data, but at least 4 blocks
    _means, sizes = blocks(x, strain, 1.0, block_strain=0.5)
    assert sizes.sum() == np.sum(strain >= 1.0)


def test_pooling_over_seeds_weights_by_samples():
    st = pooled_stats([np.array([1.0, 3.0]), np.array([2.0])], [np.array([10, 10]), np.array([20])])
    assert st.mean == pytest.approx(2.0)
    assert st.n_blocks == 3
    assert st.err == pytest.approx(np.std([1, 3, 2], ddof=1) / np.sqrt(3))


def test_too_few_samples_is_a_user_error():
    with pytest.raises(UserError):
        block_average(np.ones(5), np.arange(5) * 0.1, transient=10.0)


def test_autocorrelation_strain_of_ar1():
    """tau_int of AR(1) = dt (1 + rho) / (2 (1 - rho)) (within 15 % for 20000 samples)."""
    from polysusp.analysis.timeavg import autocorrelation_strain

    rng = np.random.default_rng(5)
    rho, dt = 0.9, 0.01
    x = _ar1(rng, 20000, rho)
    s = np.arange(x.size) * dt
    tau = autocorrelation_strain(x, s, transient=0.0)
    assert tau == pytest.approx(dt * (1 + rho) / (2 * (1 - rho)), rel=0.15)
    white = autocorrelation_strain(rng.standard_normal(20000), s, 0.0)
    assert white == pytest.approx(0.5 * dt, rel=0.2)
