"""Standard errors of time averages and of means over seeds (the lowest layer, beside psd).

The one estimator of the project: run files (``eta_r_rel_error``, the stopping rule of
precision-targeted runs), datasets, fits and verdicts use it. Method (stated in every
dataset's ``error_method`` attribute, :data:`ERROR_METHOD`):

1. **One run.** Samples with ``strain >= transient`` (spacing dt [strain]) are one stationary
   series x_1..x_n. Its integrated autocorrelation time tau [samples] is Geyer's (1992)
   initial monotone sequence estimate (:func:`integrated_time`; tau = g / 2 with g the
   statistical inefficiency of ``pymbar.timeseries``, Chodera 2016). The series is cut into
   B equal blocks of about :data:`BLOCK_TAUS` tau (B between :data:`MIN_BLOCKS` and
   :data:`MAX_BLOCKS`); the error is ``std(block means, ddof=1) / sqrt(B)`` with B - 1
   degrees of freedom (batch means, Flyvbjerg & Petersen 1989; the Student quantile of few
   blocks covers the noise of the error itself). With fewer than :data:`MIN_INDEPENDENT`
   independent samples n / (2 tau) the estimate of tau is itself biased low (that of a short
   series is) and every estimator undercovers: the error is reported with 0 degrees of
   freedom and no verdict rests on it (validation/estimators_ar1.py measures all of this
   on AR(1) series).
2. **Several seeds.** With at least :data:`MIN_SEEDS` seeds the seed means are independent
   draws: mean of the seed means, ``std(seed means, ddof=1) / sqrt(K)``, K - 1 degrees of
   freedom. This error also sees a run that sat in one long-lived state, which one run's own
   autocorrelation cannot. With fewer seeds the run errors are combined (Welch-Satterthwaite
   degrees of freedom, :func:`welch_dof`).
3. **Intervals** are ``mean +- t err`` with t the Student quantile of the degrees of freedom at
   the two-sided level :data:`LEVEL` (the normal 2 sigma): :func:`t_factor`.

Calibration against seed scatter: validation/calibrate_errors.py, docs/simulator.md.
Units are those of the input series (strain for ``strain``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import special as _special  # the quantiles scipy.stats.t/norm.ppf use, without
# importing scipy.stats (about 0.5 s of every process's start-up)

from .errors import UserError

ERROR_METHOD = (
    "per run: samples after the transient in 4-32 equal blocks of ~16 integrated "
    "autocorrelation times (Geyer), err = std(block means)/sqrt(blocks), dof = blocks - 1 "
    "(0 below 8 independent samples n/(2 tau)); >= 3 seeds: err = std(seed means)/sqrt(K), "
    "dof = K - 1; intervals mean +- t(dof) err at the two-sided level of the normal 2 sigma"
)
#: block length of one run's batch means in integrated autocorrelation times (blocks of
#: 8 independent samples: their means are nearly uncorrelated, the bias of the error < 5 %)
BLOCK_TAUS = 16.0
#: fewest and most blocks of one run (Student t with blocks - 1 degrees of freedom covers
#: the noise of few blocks; more than 32 add little)
MIN_BLOCKS = 4
MAX_BLOCKS = 32
#: fewest independent samples n / (2 tau) of one run whose error can carry a verdict: below
#: it tau is underestimated and intervals undercover (validation/estimators_ar1.py)
MIN_INDEPENDENT = 8.0
#: fewest seeds whose scatter is the error of a point (module docstring, item 2)
MIN_SEEDS = 3
#: two-sided coverage of intervals: that of the normal +- 2 sigma (0.9545)
LEVEL = math.erf(2.0 / math.sqrt(2.0))


@dataclass(frozen=True)
class Estimate:
    """A mean, its standard error and the degrees of freedom of that error.

    ``dof`` 0 means the error cannot carry a verdict (too few independent samples); ``tau``
    is the integrated autocorrelation time [strain] of a run (NaN for a mean over seeds),
    ``n_independent`` the independent samples behind the error (n / 2 tau, or the seeds),
    ``n_seeds`` the runs averaged.
    """

    mean: float
    err: float
    dof: float
    tau: float = math.nan
    n_independent: float = math.nan
    n_seeds: int = 1

    @property
    def decidable(self) -> bool:
        """True if the error may decide a verdict (at least one degree of freedom)."""
        return math.isfinite(self.err) and self.dof >= 1.0

    def half_width(self, level: float = LEVEL) -> float:
        """Half width of the interval at ``level`` (inf if not decidable)."""
        return t_factor(self.dof, level) * self.err


def t_factor(dof: float, level: float = LEVEL) -> float:
    """Student-t quantile of a two-sided interval at ``level`` with ``dof`` degrees of
    freedom (2.0 for infinitely many at the default level; inf below 1)."""
    if not dof >= 1.0:
        return math.inf
    if math.isinf(dof):
        return float(_special.ndtri(0.5 + level / 2.0))
    return float(_special.stdtrit(dof, 0.5 + level / 2.0))


def welch_dof(errors, dofs) -> float:
    """Welch-Satterthwaite degrees of freedom of a sum of independent terms with standard
    errors ``errors`` (already multiplied by their coefficients) and ``dofs``; 0 if any term
    has none, inf if all have infinitely many."""
    e = np.asarray(errors, dtype=float)
    d = np.asarray(dofs, dtype=float)
    if e.size == 0 or np.any(~(d >= 1.0)) or np.any(~np.isfinite(e)):
        return 0.0
    num = float(np.sum(e**2)) ** 2
    den = float(np.sum(np.where(np.isinf(d), 0.0, e**4 / np.where(np.isinf(d), 1.0, d))))
    if num == 0.0:
        return float(np.min(d))
    return math.inf if den == 0.0 else num / den


def _autocorrelation(x: np.ndarray) -> np.ndarray:
    """Normalised autocorrelation of ``x`` (mean removed) at lags 0..n-1 (FFT)."""
    x = x - x.mean()
    n = x.size
    f = np.fft.rfft(x, 2 * n)
    acf = np.fft.irfft(f * np.conj(f))[:n]
    return acf / acf[0] if acf[0] > 0 else np.zeros(n)


def integrated_time(x) -> float:
    """Integrated autocorrelation time tau = 1/2 + sum_k rho_k of ``x`` [samples].

    Geyer's initial monotone sequence estimator (Geyer 1992, Stat. Sci. 7, 473): the sums of
    adjacent autocorrelations Gamma_m = rho_2m + rho_2m+1 are kept while positive and made
    non-increasing, tau = -1/2 + sum Gamma_m; at least 1/2 (uncorrelated samples).
    """
    x = np.asarray(x, dtype=float)
    if x.size < 2:
        return 0.5
    rho = _autocorrelation(x)
    m = rho.size // 2
    gam = rho[0:2 * m:2] + rho[1:2 * m:2]
    stop = np.flatnonzero(gam <= 0.0)
    gam = gam[: stop[0] if stop.size else m]
    if gam.size == 0:
        return 0.5
    return max(-0.5 + float(np.sum(np.minimum.accumulate(gam))), 0.5)


def _after(values, strain, transient) -> tuple[np.ndarray, np.ndarray]:
    values = np.asarray(values, dtype=float)
    strain = np.asarray(strain, dtype=float)
    if values.shape != strain.shape or values.ndim != 1:
        raise UserError("time series and strain must be 1-d arrays of equal length")
    keep = (strain >= transient - 1e-9) & np.isfinite(values)
    return values[keep], strain[keep]


def time_average(values, strain, transient: float) -> Estimate:
    """Mean of one run's series after ``transient`` [strain] and its standard error
    (module docstring, item 1). UserError with fewer than 2 samples after the transient."""
    x, s = _after(values, strain, transient)
    n = x.size
    if n < 2:
        raise UserError(
            f"only {n} samples after the transient (strain >= {transient}); run longer "
            "or shorten simulation.transient"
        )
    dt = float(np.median(np.diff(s)))
    tau = integrated_time(x)
    n_ind = n / (2.0 * tau)
    nb = int(np.clip(np.floor(n / (BLOCK_TAUS * tau)), MIN_BLOCKS, MAX_BLOCKS))
    nb = min(nb, n)
    means = np.array([p.mean() for p in np.array_split(x, nb)])
    err = float(means.std(ddof=1) / math.sqrt(nb)) if nb > 1 else math.inf
    dof = float(nb - 1) if n_ind >= MIN_INDEPENDENT else 0.0
    return Estimate(float(x.mean()), err, dof, tau * dt, n_ind, 1)


def seed_mean(runs: list[Estimate]) -> Estimate:
    """One point from the estimates of its runs (one per seed; module docstring, item 2)."""
    if not runs:
        raise UserError("no runs to average")
    k = len(runs)
    means = np.array([r.mean for r in runs], dtype=float)
    mean = float(means.mean())
    tau = float(np.nanmean([r.tau for r in runs])) if any(
        math.isfinite(r.tau) for r in runs) else math.nan
    if k >= MIN_SEEDS:
        return Estimate(mean, float(means.std(ddof=1) / math.sqrt(k)), float(k - 1), tau,
                        float(k), k)
    if k == 1:
        return runs[0]
    errs = np.array([r.err for r in runs], dtype=float) / k
    return Estimate(mean, float(math.sqrt(np.sum(errs**2))),
                    welch_dof(errs, [r.dof for r in runs]), tau,
                    float(sum(r.n_independent for r in runs)), k)


def ar1_sem(sigma: float, rho: float, n: int) -> float:
    """Exact standard error of the mean of n samples of a stationary AR(1) series.

    ``sigma`` is the stationary standard deviation, ``rho`` the lag-1 correlation:
    Var(mean) = sigma^2/n * [1 + 2 sum_{k=1}^{n-1} (1 - k/n) rho^k].
    """
    k = np.arange(1, n)
    factor = 1.0 + 2.0 * np.sum((1.0 - k / n) * rho**k)
    return float(sigma * np.sqrt(factor / n))


def ar1_series(rng: np.random.Generator, n: int, rho: float) -> np.ndarray:
    """A stationary AR(1) series of n samples, zero mean, unit variance and lag-1
    correlation ``rho`` (integrated time (1 + rho) / (2 (1 - rho)) samples): test data with a
    known standard error of the mean (:func:`ar1_sem`)."""
    e = rng.standard_normal(n) * math.sqrt(1.0 - rho**2)
    x = np.empty(n)
    x[0] = rng.standard_normal()
    for i in range(1, n):
        x[i] = rho * x[i - 1] + e[i]
    return x
