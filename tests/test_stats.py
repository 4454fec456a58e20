"""The time-average error estimator on series with known truth (AR(1)) and its pieces."""

import math

import numpy as np
import pytest
from scipy import stats as sst

from polysusp.errors import UserError
from polysusp.stats import (LEVEL, MIN_INDEPENDENT, MIN_SEEDS, Estimate, ar1_sem, ar1_series,
                            integrated_time, seed_mean, t_factor, time_average, welch_dof)


_ar1 = ar1_series


def _rho(tau):
    """Lag-1 correlation of the AR(1) series with integrated time tau [samples]."""
    return (2 * tau - 1) / (2 * tau + 1)


def _normal_z(z, dof):
    return float(sst.norm.ppf(np.clip(sst.t.cdf(z, dof), 1e-16, 1 - 1e-16)))


def test_ar1_sem_limits():
    assert ar1_sem(2.0, 0.0, 100) == pytest.approx(0.2)
    # large n: sigma * sqrt((1 + rho) / (1 - rho) / n)
    assert ar1_sem(1.0, 0.9, 10**5) == pytest.approx(np.sqrt(19 / 1e5), rel=1e-3)


def test_integrated_time_of_ar1_and_white_noise():
    """tau_int of AR(1) = (1 + rho) / (2 (1 - rho)) samples (within 10 % for 20000 samples)."""
    rng = np.random.default_rng(5)
    assert integrated_time(_ar1(rng, 20000, 0.9)) == pytest.approx(9.5, rel=0.10)
    assert integrated_time(rng.standard_normal(20000)) == pytest.approx(0.5, abs=0.05)
    assert integrated_time(np.ones(10)) == 0.5


@pytest.mark.parametrize("tau, n", [(5.0, 1000), (17.0, 1000), (5.0, 300)])
def test_intervals_cover_the_true_mean(tau, n):
    """With >= 30 independent samples the t intervals are calibrated: rms normal-equivalent
    z of the true mean within 0.12 of 1 and |z| > 2 in 1.5-9 % of 300 runs; the error is
    within 15 % of the exact standard error (rms over runs; the median of few blocks'
    errors lies below it). The naive error of uncorrelated
    samples would be sqrt(2 tau) = 3-6x too small, so the test can fail."""
    rng = np.random.default_rng(int(tau * n))
    exact = ar1_sem(1.0, _rho(tau), n)
    strain = 2.0 + np.arange(n) * 0.01
    z, ratio = [], []
    for _ in range(300):
        est = time_average(_ar1(rng, n, _rho(tau)), strain, transient=2.0)
        assert est.decidable and est.dof >= 3
        z.append(_normal_z(est.mean / est.err, est.dof))
        ratio.append(est.err / exact)
    z = np.array(z)
    assert abs(math.sqrt(np.mean(z**2)) - 1.0) < 0.12
    assert 0.015 < np.mean(np.abs(z) > 2) < 0.09
    assert math.sqrt(np.mean(np.square(ratio))) == pytest.approx(1.0, abs=0.15)
    assert est.tau == pytest.approx(tau * 0.01, rel=0.5)  # in strain


def test_short_runs_are_not_decidable():
    """n / (2 tau) ~ 1.2 independent samples (41 samples, tau 17: the smoke tier at phi = 0.6)
    give an error that undercovers; most such runs must say so (dof 0)."""
    rng = np.random.default_rng(2)
    strain = np.arange(41) * 0.01
    dec = [time_average(_ar1(rng, 41, _rho(17.0)), strain, 0.0).decidable for _ in range(300)]
    assert np.mean(dec) < 0.3
    est = time_average(_ar1(rng, 41, _rho(17.0)), strain, 0.0)
    assert est.n_independent < 3 * MIN_INDEPENDENT and math.isfinite(est.err)


def test_transient_is_dropped():
    strain = np.arange(0, 301) * 0.01
    x = np.where(strain < 1.0, 100.0, 1.0) + 0.01 * np.sin(strain * 40)
    est = time_average(x, strain, transient=1.0)
    assert est.mean == pytest.approx(1.0, abs=1e-3)


def test_too_few_samples_is_a_user_error():
    with pytest.raises(UserError):
        time_average(np.ones(5), np.arange(5) * 0.1, transient=10.0)
    with pytest.raises(UserError):
        seed_mean([])


def test_t_factor():
    assert t_factor(math.inf) == pytest.approx(2.0)
    assert LEVEL == pytest.approx(0.9545, abs=1e-4)
    # the same quantiles as scipy.stats, to the last bit (stats uses scipy.special directly)
    for dof in (1, 1.5, 2, 3, 4.3, 12.9, 31, 1e4):
        assert t_factor(dof) == sst.t.ppf(0.5 + LEVEL / 2, dof)
    assert t_factor(math.inf) == sst.norm.ppf(0.5 + LEVEL / 2)
    assert t_factor(2) > t_factor(10) > t_factor(1000) > 2.0
    assert t_factor(0.0) == math.inf


def test_welch_dof():
    assert welch_dof([1.0, 1.0], [4, 4]) == pytest.approx(8.0)  # equal terms add up
    assert welch_dof([1.0, 0.0], [3, 100]) == pytest.approx(3.0)  # one term dominates
    assert welch_dof([1.0, 1.0], [4, 0]) == 0.0  # a non-decidable term
    assert welch_dof([1.0], [math.inf]) == math.inf


def test_seed_mean_uses_the_seed_scatter_from_min_seeds():
    runs = [Estimate(m, 0.01, 20.0, 0.1, 30.0) for m in (1.0, 2.0, 3.0)]
    st = seed_mean(runs)
    assert MIN_SEEDS == 3
    assert st.mean == 2.0 and st.dof == 2.0 and st.n_seeds == 3
    assert st.err == pytest.approx(1.0 / math.sqrt(3))  # std 1 / sqrt(3), not the 0.01s
    two = seed_mean(runs[:2])
    assert two.err == pytest.approx(math.hypot(0.01, 0.01) / 2)
    assert two.dof == pytest.approx(40.0) and two.n_seeds == 2
    assert seed_mean(runs[:1]) == runs[0]


def test_seed_scatter_catches_a_run_stuck_in_one_state():
    """Three runs whose own errors are tiny but whose means differ (long-lived states): the
    point's error is their scatter, so a t interval holds the mean of all states."""
    rng = np.random.default_rng(9)
    strain = np.arange(2000) * 0.01
    runs = [time_average(level + 0.01 * _ar1(rng, 2000, 0.5), strain, 0.0)
            for level in (1.0, 1.0, 0.5)]
    assert all(r.err < 0.002 for r in runs)
    st = seed_mean(runs)
    assert st.half_width() > abs(st.mean - 0.8333)
    assert st.err > 0.1
