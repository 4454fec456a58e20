"""Discrete radius samples of N particles drawn the way the paper does it (Sec. II, IV.A).

Recipe (all lengths in units of <a>):

1. **Truncation window.** Radii are restricted to ``[a_lo, a_hi]`` with
   ``a_hi/a_lo = max_size_ratio`` (4), centred on the median in the variable in which the
   distribution is Gaussian: ``[1 - k, 1 + k]`` with ``k = (r-1)/(r+1)`` for the normal
   family (``[0.4, 1.6]`` for r = 4), ``[m/sqrt(r), m sqrt(r)]`` with the median
   ``m = e^mu`` for the log-normal family (``[0.479, 1.916]`` at alpha = 0.3). This is the
   window of ratio r holding the largest probability for the log-normal case and the
   symmetric one (keeping S = 0) for the normal case. Radii are drawn from the truncated
   distribution (inverse-cdf sampling of a uniform variate restricted to
   ``[F(a_lo), F(a_hi)]``, i.e. exactly "resample outside the window"). An ``alpha`` whose
   window cuts away more than ``max_truncated_mass`` (2 %) of the distribution is refused
   as too large for the truncation (normal alpha > 0.258, log-normal alpha > 0.305).
2. **Resolution.** Each radius is rounded to the nearest multiple of ``resolution`` (0.01),
   then clipped to the window snapped inwards to that grid, so ``a_max/a_min <= r`` holds
   exactly after rounding.
3. **Candidates.** ``candidates`` (10^4) independent sets of ``n`` radii are drawn from one
   ``numpy.random.Generator(PCG64(seed))`` stream, candidate i using the i-th block of n
   uniform variates (chunking for memory does not change the result).
4. **Fit.** Each candidate's histogram is compared with the analytic truncated pdf. Bins:
   ``b = max(1, round(alpha/(4 resolution)))`` grid points per bin (bin width about
   sigma/4: 0.01 at alpha = 0.05, 0.05 at alpha = 0.2), bin edges half-way between grid
   points, starting at the lowest grid point of the window. The error is the bin-width
   weighted squared difference of densities, ``sum_j w_j (h_j - P_j/w_j)^2`` [1/<a>], where
   ``h_j = count_j/(n w_j)`` and ``P_j`` is the exact probability that a rounded radius falls
   in bin j (so the expected histogram is unbiased). The candidate with the least error is
   kept (the first one on ties).
5. **No rescaling.** The kept radii stay on the 0.01 grid, as in the paper; their mean is
   recorded (``mean`` attribute; within about 0.5 % of 1: the truncation of the log-normal
   upper tail lowers it by 0.5 % at alpha = 0.3). Volume fractions downstream are computed
   from the actual radii, so nothing depends on the mean being exactly 1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from ..version import __version__
from ..case import Case
from ..errors import UserError
from .distributions import Distribution, distribution
from .moments import moments

#: defaults of the paper
N_PARTICLES = 1000
CANDIDATES = 10_000
RESOLUTION = 0.01
MAX_SIZE_RATIO = 4.0
MAX_TRUNCATED_MASS = 0.02
#: range quoted by the paper for "> 96 % of radii" at the largest alpha
PAPER_RANGE = (0.4, 1.6)
#: uniform variates per chunk (memory bound only; the result does not depend on it)
CHUNK_VALUES = 2_000_000


@dataclass(frozen=True)
class Grid:
    """Truncation window, rounding grid and histogram bins of one (family, alpha) case.

    ``lo``, ``hi`` [<a>]: the continuous window; ``k_lo``, ``k_hi``: the lowest and highest
    allowed grid index (radius = k * resolution); ``per_bin``: grid points per bin;
    ``edges`` [<a>]: histogram bin edges; ``prob``: exact probability of each bin; ``mass``:
    probability of the untruncated distribution inside the window.
    """

    dist: Distribution
    resolution: float
    lo: float
    hi: float
    k_lo: int
    k_hi: int
    per_bin: int
    edges: np.ndarray
    prob: np.ndarray
    mass: float

    @property
    def widths(self) -> np.ndarray:
        """Bin widths [<a>]."""
        return np.diff(self.edges)

    @property
    def n_bins(self) -> int:
        return len(self.prob)

    def radii(self, k) -> np.ndarray:
        """Radii [<a>] of grid indices ``k``, as the nearest doubles to the decimal values."""
        decimals = max(0, -math.floor(math.log10(self.resolution) + 1e-9))
        return np.round(np.asarray(k) * self.resolution, decimals + 6)


def truncation_window(dist: Distribution, max_size_ratio: float = MAX_SIZE_RATIO) -> tuple[float, float]:
    """The window ``(a_lo, a_hi)`` [<a>] with ``a_hi/a_lo = max_size_ratio`` (rule 1 above)."""
    r = float(max_size_ratio)
    if not r > 1.0:
        raise UserError(f"max_size_ratio must be > 1, got {r:g}")
    if dist.family == "normal":
        k = (r - 1.0) / (r + 1.0)
        return dist.mean * (1.0 - k), dist.mean * (1.0 + k)
    m = dist.median
    return m / math.sqrt(r), m * math.sqrt(r)


def make_grid(family: str, alpha: float, resolution: float = RESOLUTION,
              max_size_ratio: float = MAX_SIZE_RATIO,
              max_truncated_mass: float = MAX_TRUNCATED_MASS) -> Grid:
    """Window, grid and bins of a case; :class:`UserError` if alpha is too large for the window."""
    dist = distribution(family, alpha)
    resolution = float(resolution)
    if not (0 < resolution <= 0.1):
        raise UserError(f"radius resolution must be in (0, 0.1], got {resolution:g}")
    lo, hi = truncation_window(dist, max_size_ratio)
    mass = float(dist.cdf(hi) - dist.cdf(lo))
    if 1.0 - mass > max_truncated_mass:
        raise UserError(
            f"alpha={dist.alpha:g} is too large for the {family} family with a_max/a_min <= "
            f"{max_size_ratio:g}: the window [{lo:.3f}, {hi:.3f}] would cut {100 * (1 - mass):.1f} % "
            f"of the distribution (limit {100 * max_truncated_mass:g} %); use a smaller alpha"
        )
    k_lo = math.ceil(lo / resolution - 1e-9)
    k_hi = math.floor(hi / resolution + 1e-9)
    if k_hi - k_lo < 2:
        raise UserError(f"radius resolution {resolution:g} is too coarse for alpha={dist.alpha:g}")
    per_bin = max(1, math.floor(dist.alpha / (4.0 * resolution) + 0.5))
    starts = np.arange(k_lo, k_hi + 1, per_bin)
    edges = np.append((starts - 0.5) * resolution, (k_hi + 0.5) * resolution)
    # probability of each bin for rounded-and-clipped radii: the end bins also collect the
    # parts of the window beyond the outermost half-grid points
    cut = np.clip(edges, lo, hi)
    cut[0], cut[-1] = lo, hi
    prob = np.diff(dist.cdf(cut)) / mass
    return Grid(dist, resolution, lo, hi, k_lo, k_hi, per_bin, edges, prob, mass)


def draw_indices(rng: np.random.Generator, grid: Grid, m: int, n: int) -> np.ndarray:
    """``(m, n)`` grid indices of m candidates of n radii from the truncated, rounded distribution."""
    dist = grid.dist
    f_lo, f_hi = dist.cdf(grid.lo), dist.cdf(grid.hi)
    u = rng.random((m, n))
    u *= f_hi - f_lo
    u += f_lo
    a = dist.ppf(u)
    a /= grid.resolution
    k = np.rint(a, out=a).astype(np.int64)
    np.clip(k, grid.k_lo, grid.k_hi, out=k)
    return k


def fit_errors(k: np.ndarray, grid: Grid) -> np.ndarray:
    """Least-squares error (rule 4 above) of each row of grid indices ``k`` (m, n) [1/<a>]."""
    m, n = k.shape
    nb = grid.n_bins
    j = (k - grid.k_lo) // grid.per_bin
    j += (np.arange(m, dtype=np.int64) * nb)[:, None]
    counts = np.bincount(j.ravel(), minlength=m * nb).reshape(m, nb)
    w = grid.widths
    h = counts / (n * w)
    diff = h - grid.prob / w
    return (diff * diff) @ w


def histogram(radii, grid: Grid) -> np.ndarray:
    """Normalised histogram (density [1/<a>]) of ``radii`` on the bins of ``grid``."""
    k = np.rint(np.asarray(radii, dtype=float) / grid.resolution).astype(np.int64)
    counts = np.bincount((np.clip(k, grid.k_lo, grid.k_hi) - grid.k_lo) // grid.per_bin,
                         minlength=grid.n_bins)
    return counts / (k.size * grid.widths)


def _check_int(name: str, value, minimum: int) -> int:
    if isinstance(value, bool) or not float(value).is_integer() or int(value) < minimum:
        raise UserError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def sample_psd(family: str, alpha: float, n: int = N_PARTICLES, candidates: int = CANDIDATES,
               seed: int = 0, resolution: float = RESOLUTION,
               max_size_ratio: float = MAX_SIZE_RATIO,
               max_truncated_mass: float = MAX_TRUNCATED_MASS, case: str | None = None) -> xr.Dataset:
    """Best of ``candidates`` samples of ``n`` radii (module docstring); an xarray Dataset.

    Variable ``radius`` [<a>] on dim ``particle`` (sorted as drawn), ``bin_edges`` [<a>] and
    ``hist_density``/``pdf_density`` [1/<a>] of the kept candidate on dim ``bin``; attributes
    record the target and realised moments, seed, candidate index and fit error. ``case``
    (the name recorded in the attributes) defaults to the design name of (family, alpha, n).
    """
    n = _check_int("number of particles n", n, 2)
    candidates = _check_int("number of candidates", candidates, 1)
    seed = _check_int("seed", seed, 0)
    grid = make_grid(family, alpha, resolution, max_size_ratio, max_truncated_mass)
    rng = np.random.default_rng(seed)
    chunk = max(1, CHUNK_VALUES // n)
    best_err, best_idx, best_k = np.inf, -1, None
    all_err = np.empty(candidates)
    for start in range(0, candidates, chunk):
        m = min(chunk, candidates - start)
        k = draw_indices(rng, grid, m, n)
        err = fit_errors(k, grid)
        all_err[start:start + m] = err
        i = int(np.argmin(err))
        if err[i] < best_err:
            best_err, best_idx, best_k = float(err[i]), start + i, k[i].copy()
    radius = grid.radii(best_k)
    mom = moments(radius)
    dist = grid.dist
    lo_p, hi_p = PAPER_RANGE
    attrs = {
        "case": case or Case(family, alpha=dist.alpha).with_n(n, N_PARTICLES).name,
        "family": family,
        "n_particles": n,
        "alpha_target": dist.alpha,
        "skewness_target": dist.skewness,
        "mu": dist.mu,
        "sigma": dist.sigma,
        "mean": mom["mean"],
        "alpha": mom["alpha"],
        "skewness": mom["skewness"],
        "seed": seed,
        "rng": "numpy.random.default_rng (PCG64)",
        "candidates": candidates,
        "candidate_index": best_idx,
        "fit_error": best_err,
        "fit_error_median": float(np.median(all_err)),
        "resolution": grid.resolution,
        "max_size_ratio": float(max_size_ratio),
        "max_truncated_mass": float(max_truncated_mass),
        "window_lo": grid.lo,
        "window_hi": grid.hi,
        "truncated_mass": 1.0 - grid.mass,
        "bin_width": grid.per_bin * grid.resolution,
        "a_min": float(radius.min()),
        "a_max": float(radius.max()),
        "size_ratio": float(radius.max() / radius.min()),
        "fraction_in_0.4_1.6": float(np.mean((radius >= lo_p - 1e-12) & (radius <= hi_p + 1e-12))),
        "truncation_rule": "median-centred window a_hi/a_lo = max_size_ratio (Gaussian variable), "
                           "inverse-cdf sampling inside it, rounding to resolution, clip to grid",
        "polysusp_version": __version__,
    }
    centres = 0.5 * (grid.edges[1:] + grid.edges[:-1])
    ds = xr.Dataset(
        {
            "radius": ("particle", radius, {"units": "<a>", "long_name": "particle radius"}),
            "bin_edges": ("bin_edge", grid.edges, {"units": "<a>", "long_name": "histogram bin edges"}),
            "hist_density": ("bin", histogram(radius, grid),
                             {"units": "1/<a>", "long_name": "normalised histogram of the radii"}),
            "pdf_density": ("bin", grid.prob / grid.widths,
                            {"units": "1/<a>", "long_name": "bin-averaged truncated analytic pdf"}),
        },
        coords={"particle": np.arange(n), "bin": centres},
        attrs=attrs,
    )
    ds["bin"].attrs.update(units="<a>", long_name="histogram bin centre")
    return ds
