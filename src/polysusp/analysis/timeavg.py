"""Steady-state time averages with batch-means (block-average) standard errors.

Method (stated in every dataset's ``error_method`` attribute, see :data:`ERROR_METHOD`):

1. Within one run, samples with ``strain >= transient`` are kept and cut into contiguous
   blocks of about ``block_strain`` strain units (at least ``min_blocks`` blocks; the block is
   shortened if the run is too short, with a floor of 2 samples per block). Blocks of a few
   stress-correlation times are nearly independent (Flyvbjerg & Petersen 1989, J. Chem. Phys.
   91, 461), so their means are treated as independent draws.
2. Across seeds, the block means of all runs are pooled: the estimate is the sample-weighted
   mean of all post-transient samples, the standard error ``std(block means, ddof=1) /
   sqrt(total number of blocks)``. Pooling gives more degrees of freedom than averaging a few
   seed means, and seed-to-seed differences appear in the spread of the pooled blocks.

Units are those of the input series (strain for ``strain``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import UserError

ERROR_METHOD = (
    "batch means: per run, samples after the transient cut into contiguous blocks of "
    "~block_strain strain (>= min_blocks blocks); block means of all seeds pooled; "
    "value = mean of all post-transient samples, err = std(block means, ddof=1)/sqrt(n_blocks)"
)
#: default block length [strain] and least number of blocks of :func:`blocks` (the
#: campaign's ``simulation.block_strain`` / ``min_blocks`` and ``polysusp simulate
#: --target-error`` start from these)
BLOCK_STRAIN = 1.0
MIN_BLOCKS = 4


@dataclass(frozen=True)
class BlockStats:
    """Result of a block average: mean, standard error, block means and sizes (samples)."""

    mean: float
    err: float
    block_means: np.ndarray
    block_sizes: np.ndarray

    @property
    def n_blocks(self) -> int:
        return int(self.block_means.size)


def blocks(
    values: np.ndarray,
    strain: np.ndarray,
    transient: float,
    block_strain: float = BLOCK_STRAIN,
    min_blocks: int = MIN_BLOCKS,
) -> tuple[np.ndarray, np.ndarray]:
    """Block means and block sizes (samples) of ``values`` after ``transient`` [strain]."""
    values = np.asarray(values, dtype=float)
    strain = np.asarray(strain, dtype=float)
    if values.shape != strain.shape or values.ndim != 1:
        raise UserError("time series and strain must be 1-d arrays of equal length")
    keep = (strain >= transient - 1e-9) & np.isfinite(values)
    v = values[keep]
    if v.size < 2:
        raise UserError(
            f"only {v.size} samples after the transient (strain >= {transient}); run longer "
            "or shorten simulation.transient"
        )
    span = float(strain[keep][-1] - strain[keep][0]) if v.size > 1 else 0.0
    span += span / max(v.size - 1, 1)  # one sample interval: n samples cover n intervals
    nb = int(np.floor(span / block_strain + 1e-9)) if block_strain > 0 else 0
    nb = max(nb, min_blocks)
    nb = min(nb, v.size // 2)
    nb = max(nb, 1)
    parts = np.array_split(v, nb)
    means = np.array([p.mean() for p in parts])
    sizes = np.array([p.size for p in parts])
    return means, sizes


def pooled_stats(block_means: list[np.ndarray], block_sizes: list[np.ndarray]) -> BlockStats:
    """Pool the blocks of several runs (one array per run) into one mean and standard error.

    With a single block overall the error is NaN (not estimable).
    """
    m = np.concatenate([np.asarray(b, float) for b in block_means])
    s = np.concatenate([np.asarray(b, float) for b in block_sizes])
    if m.size == 0:
        raise UserError("no blocks to average")
    mean = float(np.sum(m * s) / np.sum(s))
    err = float(np.std(m, ddof=1) / np.sqrt(m.size)) if m.size > 1 else float("nan")
    return BlockStats(mean, err, m, s)


def block_average(
    values: np.ndarray,
    strain: np.ndarray,
    transient: float,
    block_strain: float = BLOCK_STRAIN,
    min_blocks: int = MIN_BLOCKS,
) -> BlockStats:
    """Mean and batch-means standard error of one run's series after the transient."""
    means, sizes = blocks(values, strain, transient, block_strain, min_blocks)
    return pooled_stats([means], [sizes])


def ar1_sem(sigma: float, rho: float, n: int) -> float:
    """Exact standard error of the mean of n samples of a stationary AR(1) series.

    ``sigma`` is the stationary standard deviation, ``rho`` the lag-1 correlation:
    Var(mean) = sigma^2/n * [1 + 2 sum_{k=1}^{n-1} (1 - k/n) rho^k].
    """
    k = np.arange(1, n)
    factor = 1.0 + 2.0 * np.sum((1.0 - k / n) * rho**k)
    return float(sigma * np.sqrt(factor / n))


def autocorrelation_strain(values: np.ndarray, strain: np.ndarray, transient: float,
                           max_lag_fraction: float = 0.25) -> float:
    """Integrated autocorrelation time of a series after the transient [strain].

    tau_int = dt * (1/2 + sum_k rho_k), summing the normalised autocorrelation up to its first
    non-positive value (Geyer's initial positive sequence), at most ``max_lag_fraction`` of
    the series. Var(mean) ~ 2 tau_int sigma^2 / T, so blocks should be several tau_int long.
    NaN if fewer than 8 samples.
    """
    values = np.asarray(values, float)
    strain = np.asarray(strain, float)
    keep = (strain >= transient - 1e-9) & np.isfinite(values)
    x = values[keep]
    if x.size < 8:
        return float("nan")
    dt = float(np.median(np.diff(strain[keep])))
    x = x - x.mean()
    var = float(np.dot(x, x))
    if var == 0.0:
        return 0.5 * dt
    n = x.size
    f = np.fft.rfft(x, 2 * n)
    acf = np.fft.irfft(f * np.conj(f))[: int(max_lag_fraction * n) + 1] / var
    total = 0.5
    for rho in acf[1:]:
        if rho <= 0:
            break
        total += rho
    return float(total * dt)
