"""The paper's statements as numbers: rheology + fits -> claims table (csv and LaTeX).

Each claim is one :class:`Claim` entry of :func:`definitions`: a statement, the paper's value
(text as stated in Pednekar et al. 2018), the null it must be told apart from, a
:class:`~polysusp.analysis.verdict.Criterion` (paper range, tolerance, null ranges) and a
``compute`` function of the :class:`Inputs` (rheology and fits datasets, selected through
the case coordinates by :mod:`polysusp.analysis.select`) returning our value, one standard
error and its degrees of freedom (Welch-Satterthwaite over the points it combines,
:func:`polysusp.stats.welch_dof`; 0 if a point's error may not decide a verdict). The verdict (reproduced / contradicted / inconclusive / not run) follows
:mod:`polysusp.analysis.verdict`. Adding a claim is adding an entry; claims computed from
another table are passed to :func:`claims_table` as ``extra``.

Quantities (all at the claims' phi, default 0.6, unless stated):

- reduction ``1 - eta_r / eta_r(mono)``, error from the interval of ln(eta_r / eta_r(mono))
  (:func:`reduction`; first-order for small errors);
- zeta of the eta_r minimum: :func:`zeta_min` of the bidisperse points (parabola in ln eta_r
  fitted to the lowest point, its neighbours and the points within 0.15 of it; the interval
  is that of the redrawn vertices themselves, each point drawn from Student t with its
  degrees of freedom);
- "equal" claims (small alpha vs mono, polydisperse vs equivalent bidisperse, N repeats):
  the mean over phi of ``ln(a / b)`` (:func:`log_ratio`), null ``|ln(a / b)| >= ln 1.1``;
- orderings: the step between neighbours with the smallest step / error, with its error;
- the phi/phi_m collapse: excess variance of ln eta_r about (1 - phi/phi_m)^-2 beyond the
  noise, over the curves the paper collapses (:func:`collapse_excess`).

Columns: :data:`COLUMNS`. ``needed_error`` is the error at which the claim could be decided
were our value the paper's (:meth:`~polysusp.analysis.verdict.Criterion.needed_error`),
``decision_error`` the error at which our value would be decided either way
(:meth:`~polysusp.analysis.verdict.Criterion.decision_error`); ``planned_in``, for a row
not decided (inconclusive or not run), the tier whose campaign names the claim and its
per-claim target (:func:`planned_in`), or :data:`NOT_PLANNED`.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial

import numpy as np
import xarray as xr

from ..case import N_SUFFIX
from ..errors import UserError
from ..markup import tex_escape
from ..stats import LEVEL, welch_dof
from . import select
from .aggregate import layered_points
from .verdict import INF, VERDICTS, Criterion

COLUMNS = ("key", "claim", "paper_value", "null", "our_value", "error", "dof", "verdict",
           "needed_error", "decision_error", "criterion", "planned_in")

#: relative difference that counts as "different" in the claims of equality: the tolerance
#: the scorecard grants the paper's stated reductions (~0.50, ~0.75)
EQUAL_WITHIN = 0.10
#: ``planned_in`` of an undecided claim that no tier's campaign names
NOT_PLANNED = "no tier"
#: frictionless random close packing, the null of the monodisperse phi_m (friction mu = 0.2)
PHI_RCP = 0.64


@dataclass(frozen=True)
class Inputs:
    """What a claim is computed from: rheology and fits datasets, the claims' phi."""

    rheology: xr.Dataset
    fits: xr.Dataset
    phi: float = 0.6


@dataclass(frozen=True)
class Estimate:
    """Our value, its standard error (NaN if none), the degrees of freedom of that error
    (inf: normal), an explicit interval (lo, hi) where the claim has one, and a note."""

    value: float
    error: float = math.nan
    note: str = ""
    dof: float = INF
    interval: tuple[float, float] | None = None


NOT_RUN = Estimate(math.nan)


@dataclass(frozen=True)
class Claim:
    """One statement of the paper and how it is tested (module docstring)."""

    claim: str  # may hold "{phi}" (the claims' phi, e.g. "{phi:.2f}")
    paper_value: str
    null: str
    test: Criterion
    compute: Callable[[Inputs], Estimate] = field(compare=False)
    how: str = ""
    key: str = ""  # short name: snakemake target claim_<key>, campaign group key ``claims``

    def row(self, inputs: Inputs) -> dict:
        """The claims-table row (:data:`COLUMNS`)."""
        est = self.compute(inputs)
        value = float(est.value) if math.isfinite(est.value) else math.nan
        error = float(est.error) if math.isfinite(est.error) else math.nan
        criterion = "; ".join(s for s in (self.how, self.test.describe()) if s) + est.note
        if est.dof < 1 and math.isfinite(error):
            criterion += ("; not decidable: a point's error has too few independent samples "
                          "(or fewer than 3 seeds at phi >= 0.58)")
        return {"key": self.key, "claim": self.claim.format(phi=inputs.phi),
                "paper_value": self.paper_value,
                "null": self.null, "our_value": value, "error": error, "dof": float(est.dof),
                "verdict": self.test.verdict(value, error, est.dof, est.interval),
                "needed_error": self.test.needed_error(value),
                "decision_error": self.test.decision_error(value), "criterion": criterion}


# -- quantities --------------------------------------------------------------------------

def reduction(v, e, vm, em, d=INF, dm=INF) -> tuple[float, float, float]:
    """1 - v/vm, its error and degrees of freedom (of e, em: d, dm): the error is half the
    upper reach of the 2-sigma interval of ln(v/vm) (sigma = hypot(e/v, em/vm)), rho
    (exp(2 sigma) - 1) / 2, so that r +- 2 err covers that interval on both sides;
    first-order propagation (rho sigma) for small errors."""
    rho = v / vm
    sigma = math.hypot(e / v, em / vm)
    return 1.0 - rho, rho * math.expm1(2.0 * sigma) / 2.0, welch_dof([e / v, em / vm], [d, dm])


#: half-width [zeta] of the window of :func:`vertices`: the grid points within it of the
#: lowest point join the parabola fit (on the paper's 0.15-0.2 grid: the lowest point and its
#: neighbours, on a 0.05 grid up to seven points)
VERTEX_WINDOW = 0.15


def vertices(z: np.ndarray, y: np.ndarray, window: float = VERTEX_WINDOW) -> np.ndarray:
    """zeta of the minimum of each row of ``y`` (curves over ``z``, sorted): ``z[i]`` when the
    lowest point i is an end (no interior minimum), else the vertex of the parabola fitted by
    least squares to point i, its neighbours and every other point within ``window`` of
    z[i], clipped to the points fitted (``z[i]`` where the fit opens downwards). With three
    points it is the parabola through them. On a fine grid the extra points cut the noise of the vertex (seven points
    0.05 apart: half the scatter of three); a cubic part c3 (z - z0)^3 of a curve
    c2 (z - z0)^2 shifts it by about -(c3 / 2 c2) m4 / m2, m_k the k-th moment of the fitted
    points about z0: -0.009 c3/c2 for seven points 0.05 apart, -0.001 c3/c2 for three
    (tests/analysis/test_claims.py)."""
    z = np.asarray(z, dtype=float)
    y = np.atleast_2d(np.asarray(y, dtype=float))
    low = np.argmin(y, axis=1)
    out = z[low].astype(float)
    for i in np.unique(low):
        if i == 0 or i == z.size - 1:
            continue
        rows = low == i
        pts = np.flatnonzero((np.abs(z - z[i]) <= window + 1e-9)
                             | (np.abs(np.arange(z.size) - i) <= 1))
        x = z[pts] - z[i]
        design = np.stack([np.ones_like(x), x, x * x], axis=1)
        coef = np.linalg.lstsq(design, y[rows][:, pts].T, rcond=None)[0]
        b, c = coef[1], coef[2]
        with np.errstate(divide="ignore", invalid="ignore"):
            v = np.where(c > 0, z[i] - 0.5 * b / c, z[i])
        out[rows] = np.clip(v, z[pts].min(), z[pts].max())
    return out


def zeta_min(z, v, e, cases=None, n_draws: int = 4000, seed: int = 0, dof=None
             ) -> tuple[float, float, float, tuple[float, float]]:
    """zeta of the eta_r minimum, its error, degrees of freedom and interval.

    Value: :func:`vertices` of ln eta_r (parabola fitted to the lowest point, its neighbours
    and the points within :data:`VERTEX_WINDOW` of it, unweighted: the grid points have
    equal budgets, and weights from errors of three seeds, themselves uncertain by about
    50 %, would add noise; the lowest point itself when it is an end, zeta = 0 or 1: no
    minimum inside).
    Interval: the same estimate over ``n_draws`` curves with ln eta_r drawn from
    ln v + (e / v) T, T Student t with the point's degrees of freedom ``dof`` (normal where
    not given), one draw per case (``cases``: the mono point closing both ends is one
    measurement); the interval is the central 95.45 % of the draws themselves (asymmetric
    where another grid point is sometimes lowest) and the error a quarter of its width. A
    draw whose lowest point is an end counts at the end nearest the value, so the interval
    reaches the null (no interior minimum) as often as the data allow. Degrees of freedom:
    inf (the draws carry the t tails), 0 if a point has none.
    """
    z, v, e = (np.asarray(a, dtype=float) for a in (z, v, e))
    if z.size < 3:
        return math.nan, math.nan, 0.0, (math.nan, math.nan)
    d = np.full(z.size, INF) if dof is None else np.asarray(dof, dtype=float)
    cases = np.arange(z.size).astype(str) if cases is None else np.asarray(cases).astype(str)
    _, first, inv = np.unique(cases, return_index=True, return_inverse=True)
    y = np.log(v)
    best = float(vertices(z, y)[0])
    rel = np.where(np.isfinite(e), e, 0.0) / v
    rng = np.random.default_rng(seed)
    dcase = d[first]
    noise = np.stack([rng.standard_normal(n_draws) if not np.isfinite(k) or k < 1
                      else rng.standard_t(k, n_draws) for k in dcase], axis=1)[:, inv]
    draws = vertices(z, y + rel * noise)
    at_end = (draws <= z[0]) | (draws >= z[-1])
    draws = np.where(at_end, z[0] if best <= 0.5 * (z[0] + z[-1]) else z[-1], draws)
    lo, hi = (float(q) for q in np.quantile(draws, [0.5 - LEVEL / 2, 0.5 + LEVEL / 2]))
    lo, hi = min(lo, best), max(hi, best)
    out_dof = 0.0 if np.any(~(d >= 1.0)) else INF
    return best, (hi - lo) / 4.0, out_dof, (lo, hi)


def log_ratio(rheo: xr.Dataset, a: str | None, b: str | None, quantity: str = "eta_r"
              ) -> tuple[float, float, int, float]:
    """Mean over phi of ln(a / b) (``quantity`` of cases a, b), its standard error, the
    number of phi compared and the degrees of freedom (Welch over the 2 n point errors).
    Unweighted: weights from errors that scale with the noisy values would bias the mean.
    Value NaN if no phi is shared; error NaN without errors and inf where a and b differ in
    sign (no ratio to take)."""
    d, terms, dofs = [], [], []
    for phi in np.asarray(rheo["phi"].values, dtype=float):
        va, ea = select.point(rheo, a, phi, quantity)
        vb, eb = select.point(rheo, b, phi, quantity)
        if not (np.isfinite(va) and np.isfinite(vb)):
            continue
        if va * vb <= 0:
            return 0.0, INF, len(d) + 1, 0.0
        d.append(math.log(va / vb))
        terms += [ea / va, eb / vb]
        dofs += [select.point_dof(rheo, a, phi, quantity), select.point_dof(rheo, b, phi, quantity)]
    if not d:
        return math.nan, math.nan, 0, 0.0
    err = float(np.sqrt(np.sum(np.square(terms)))) / len(d)
    return float(np.mean(d)), err, len(d), welch_dof(terms, dofs)


def weakest_step(values, errors, dofs=None) -> tuple[float, float, float]:
    """The step values[k+1] - values[k] with the smallest step / combined error, its error
    and degrees of freedom (``dofs`` of the values; inf if not given): the ordering's least
    certain link (NaN with fewer than two values)."""
    dofs = [INF] * len(values) if dofs is None else list(dofs)
    steps = [(values[k + 1] - values[k], math.hypot(errors[k], errors[k + 1]),
              welch_dof([errors[k], errors[k + 1]], [dofs[k], dofs[k + 1]]))
             for k in range(len(values) - 1)]
    if not steps:
        return math.nan, math.nan, 0.0
    return min(steps, key=lambda p: p[0] / p[1] if p[1] > 0 else math.copysign(INF, p[0]))


# -- compute functions of the claims (each returns an Estimate) --------------------------

def _point(inp: Inputs, case: str | None) -> tuple[float, float, float]:
    """(value, error, dof) of eta_r of ``case`` at the claims' phi."""
    return (*select.point(inp.rheology, case, inp.phi),
            select.point_dof(inp.rheology, case, inp.phi))


def _mono(inp: Inputs) -> tuple[float, float, float]:
    return _point(inp, select.one_case(inp.rheology, "mono"))


def _caution(inp: Inputs) -> str:
    """Note when the mono reference is layered at phi (its eta_r is then lowered), or when
    some of its runs layered and were left out of its mean."""
    mono = select.one_case(inp.rheology, "mono")
    if not mono:
        return ""
    points = layered_points(inp.rheology, [mono], [inp.phi])
    if points:
        return f"; the {mono} reference is layered (S_y = {points[0][2]:.0f}), its eta_r lowered"
    left_out = select.n_layered(inp.rheology, mono, inp.phi)
    if left_out:
        return (f"; {left_out} layered run{'s' if left_out > 1 else ''} of the {mono} "
                "reference left out of its mean")
    return ""


def zeta_of_minimum(inp: Inputs, delta: float) -> Estimate:
    """:func:`zeta_min` of the bidisperse points of ``delta`` alone (at least three): the
    monodisperse ends (zeta = 0, 1) lie 0.35 or more from any vertex the paper or the null
    puts inside (0.5, 0.85), so they never move a verdict, and leaving them out spares the
    claim the monodisperse runs (and their layering). The grid's own ends stand for them: a
    lowest point there is "no minimum inside the grid"."""
    c = select.zeta_curve(inp.rheology, delta, inp.phi, with_mono=False)
    if c["zeta"].size < 3:
        return NOT_RUN
    best, err, dof, interval = zeta_min(c["zeta"], c["value"], c["err"], c["case"],
                                        dof=c["dof"])
    return Estimate(best, err, dof=dof, interval=interval,
                    note=f"; interval [{interval[0]:.3f}, {interval[1]:.3f}] of the redrawn "
                         "vertices")


def _minimum_reduction(inp: Inputs, delta: float) -> tuple[float, float, float]:
    """Reduction from mono at the lowest bidisperse point of ``delta`` (NaN without mono or
    with fewer than two bidisperse points)."""
    c = select.zeta_curve(inp.rheology, delta, inp.phi, with_mono=False)
    vm, em, dm = _mono(inp)
    if c["zeta"].size < 2 or not np.isfinite(vm):
        return math.nan, math.nan, 0.0
    i = int(np.argmin(c["value"]))
    return reduction(c["value"][i], c["err"][i], vm, em, c["dof"][i], dm)


def reduction_at_minimum(inp: Inputs, delta: float) -> Estimate:
    r, e, d = _minimum_reduction(inp, delta)
    return Estimate(r, e, note=_caution(inp), dof=d)


def minimum_deepens(inp: Inputs, deltas) -> Estimate:
    red = [_minimum_reduction(inp, d) for d in deltas]
    red = [r for r in red if np.isfinite(r[0])]
    v, e, d = weakest_step(*zip(*red)) if red else (math.nan, math.nan, 0.0)
    return Estimate(v, e, note=_caution(inp), dof=d)


def reduction_of(inp: Inputs, family: str, alpha: float) -> Estimate:
    v, e, d = _point(inp, select.one_case(inp.rheology, family, alpha=alpha))
    vm, em, dm = _mono(inp)
    if not (np.isfinite(v) and np.isfinite(vm)):
        return NOT_RUN
    r, er, dr = reduction(v, e, vm, em, d, dm)
    return Estimate(r, er, note=_caution(inp), dof=dr)


def lower_than(inp: Inputs, low: tuple[str, float], high: tuple[str, float]) -> Estimate:
    """(eta_high - eta_low) / eta_mono: the difference of the two reductions."""
    rheo = inp.rheology
    vl, el, dl = _point(inp, select.one_case(rheo, low[0], alpha=low[1]))
    vh, eh, dh = _point(inp, select.one_case(rheo, high[0], alpha=high[1]))
    vm, em, dm = _mono(inp)
    if not (np.isfinite(vl) and np.isfinite(vh) and np.isfinite(vm)):
        return NOT_RUN
    d = (vh - vl) / vm
    terms = [eh / vm, el / vm, d * em / vm]
    return Estimate(d, float(np.sqrt(np.sum(np.square(terms)))), note=_caution(inp),
                    dof=welch_dof(terms, [dh, dl, dm]))


def equal_to(inp: Inputs, a: str | None, b: str | None, quantity: str = "eta_r") -> Estimate:
    d, s, n, dof = log_ratio(inp.rheology, a, b, quantity)
    sign = "; the two differ in sign at a phi (no ratio)" if s == INF else ""
    return Estimate(d, s, note=f"; {n} phi compared{sign}", dof=dof)


def _fit(inp: Inputs, case: str | None, name: str = "phi_m") -> tuple[float, float, float]:
    """(value, error, dof) of a fitted parameter of ``case`` (dof inf for fits without
    ``<name>_dof``)."""
    if case is None or case not in inp.fits["case"].values:
        return math.nan, math.nan, 0.0
    f = inp.fits.sel(case=case)
    err = float(f[name + "_err"]) if name + "_err" in f else math.nan
    dof = float(f[name + "_dof"]) if name + "_dof" in f else INF
    return float(f[name]), err, dof


def _curve_fit(inp: Inputs, family: str, **coords) -> tuple[float, float, float]:
    """:func:`_fit` of the system's curve (:func:`select.fitted_curves`)."""
    curves = select.fitted_curves(inp.fits, family, **coords)
    return _fit(inp, curves[0] if curves else None)


def phi_m_of(inp: Inputs, family: str, **coords) -> Estimate:
    v, e, d = _curve_fit(inp, family, **coords)
    return Estimate(v, e, dof=d)


def phi_m_rises(inp: Inputs, deltas, zeta: float) -> Estimate:
    fits = [_curve_fit(inp, "bidisperse", delta=d, zeta=zeta) for d in deltas]
    fits = [f for f in fits if np.isfinite(f[0])]
    v, e, d = weakest_step(*zip(*fits)) if fits else (math.nan, math.nan, 0.0)
    return Estimate(v, e, dof=d)


def _ln_fit(phi, y, iterations: int = 80) -> np.ndarray:
    """phi_m minimising sum((y - ln (1 - phi/phi_m)^-2)^2) over phi_m in (max phi, 1), for
    every row of ``y`` (shape (..., points); golden-section search, to 1e-16 of the interval
    after 80 steps). Returns one phi_m per row."""
    phi, y = np.asarray(phi, dtype=float), np.asarray(y, dtype=float)

    def cost(pm):
        return np.sum((y + 2.0 * np.log1p(-phi / pm[..., None])) ** 2, axis=-1)

    a = np.full(y.shape[:-1], float(phi.max()) * (1.0 + 1e-9))
    b = np.ones(y.shape[:-1])
    g = (math.sqrt(5.0) - 1.0) / 2.0
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = cost(c), cost(d)
    for _ in range(iterations):
        left = fc < fd
        a, b = np.where(left, a, c), np.where(left, d, b)
        c_new, d_new = b - g * (b - a), a + g * (b - a)
        c, d = np.where(left, c_new, d), np.where(left, c, d_new)
        fc, fd = np.where(left, cost(c), fd), np.where(left, fc, cost(d))
    return (a + b) / 2.0


#: the composition of the bidisperse phi_m curves the paper collapses (its figure 5)
ZETA_PHI_M = 0.65


def collapse_cases(fits: xr.Dataset) -> list[str]:
    """The curves the paper collapses on phi/phi_m: bidisperse at zeta 0.65 (figure 5b, every
    delta) and the normal and log-normal suspensions (figure 7), one fitted curve each
    (:func:`select.fitted_curves`). The monodisperse curve and the bidisperse systems at
    other zeta are not among them."""
    return [*select.fitted_curves(fits, "bidisperse", zeta=ZETA_PHI_M),
            *select.fitted_curves(fits, "normal"), *select.fitted_curves(fits, "lognormal")]


def collapse_excess(inp: Inputs) -> Estimate:
    """:func:`collapse_spread` over the points whose errors may decide (dof >= 1); without
    any, over all points with 0 degrees of freedom (a value, but no verdict)."""
    est = collapse_spread(inp, decidable_only=True)
    if math.isfinite(est.value):
        return est
    est = collapse_spread(inp, decidable_only=False)
    return Estimate(est.value, est.error, note=est.note + "; no point with a decidable error",
                    dof=0.0)


def _residuals(phi, y) -> tuple[np.ndarray, np.ndarray]:
    """Residuals r of ln eta_r ``y`` about the Maron-Pierce curve refitted to them
    (:func:`_ln_fit`) and the leverages h of the points in that one-parameter fit."""
    pm = _ln_fit(phi, y)[..., None]
    r = y + 2.0 * np.log1p(-phi / pm)
    g2 = (phi / (pm * (pm - phi))) ** 2  # (d ln MP / d phi_m)^2, up to a constant
    return r, g2 / np.sum(g2, axis=-1, keepdims=True)


def _excess_terms(phis, ys, ss) -> tuple[np.ndarray, np.ndarray]:
    """Per point r^2 - c and r, r from :func:`_residuals` per case and c = s^2 (1 - 2 h) + h
    sum_j h_j s_j^2 the noise's share of E[r^2] in that fit (exact for a linear one); ``ys``,
    ``ss``: per case arrays of shape (..., points of the case); points concatenated last."""
    terms, rs = [], []
    for phi, y, s in zip(phis, ys, ss):
        r, h = _residuals(phi, y)
        terms.append(r**2 - s**2 * (1.0 - 2.0 * h) - h * np.sum(h * s**2, axis=-1, keepdims=True))
        rs.append(r)
    return np.concatenate(terms, axis=-1), np.concatenate(rs, axis=-1)


def collapse_spread(inp: Inputs, decidable_only: bool = True, n_draws: int = 2000,
                    seed: int = 0) -> Estimate:
    """Spread of the phi/phi_m collapse beyond the noise, over the curves of
    :func:`collapse_cases` with a fitted phi_m: the mean of :func:`_excess_terms` of ln
    eta_r with s = eta_r_err / eta_r, phi_m refitted to ln eta_r with equal weights
    (weights from the points' own error estimates would bias the excess: a point whose
    error came out small pulls the curve to itself). 0 for a perfect collapse at any noise, D^2 for a spread D about the
    curve; clipped at 0 (a variance). Its standard error is that of the noise alone (the
    spread of these points about the curve is what is measured, not a sample of it): the
    standard deviation of the excess over ``n_draws`` redraws of every point (ln eta_r
    normal with standard deviation s, s^2 from s^2 chi^2_k / k with the point's degrees of
    freedom k), with the Welch-Satterthwaite degrees of freedom of the points' terms (var
    2 s^4 + 4 r^2 s^2 each) for the interval's Student t. Only points whose error may
    decide (dof >= 1) enter."""
    rheo = inp.rheology
    phis = np.asarray(rheo["phi"].values, dtype=float)
    curves, ys, ss, dofs = [], [], [], []
    for case in collapse_cases(inp.fits):
        v, e = select.values(rheo, case, "eta_r")
        dof = np.array([select.point_dof(rheo, case, p) for p in phis])
        ok = np.isfinite(v) & np.isfinite(e) & (e > 0) & (v > 0)
        if decidable_only:
            ok &= dof >= 1
        if ok.sum() < 2:
            continue
        curves.append(phis[ok]), ys.append(np.log(v[ok])), ss.append(e[ok] / v[ok])
        dofs.append(dof[ok])
    if not curves:
        return NOT_RUN
    terms, r = _excess_terms(curves, ys, ss)
    mean = float(np.mean(terms))
    rng = np.random.default_rng(seed)
    y_draws, s_draws = [], []
    for y, s, dof in zip(ys, ss, dofs):
        known = np.isfinite(dof) & (dof >= 1)  # else s is taken as exact
        k = np.where(known, dof, 1.0)
        chi = np.where(known, rng.chisquare(k, (n_draws, y.size)) / k, 1.0)
        y_draws.append(y + s * rng.standard_normal((n_draws, y.size)))
        s_draws.append(s * np.sqrt(chi))
    err = float(np.std(np.mean(_excess_terms(curves, y_draws, s_draws)[0], axis=-1), ddof=1))
    sd = np.concatenate(ss)
    dof = welch_dof(np.sqrt(2 * sd**4 + 4 * r**2 * sd**2), np.concatenate(dofs))
    return Estimate(max(mean, 0.0), err, dof=dof,
                    note=f"; {r.size} points of {len(curves)} curves, RMS residual "
                         f"{math.sqrt(np.mean(r**2)):.3g}")


# -- the claims: one entry each ----------------------------------------------------------

NO_REDUCTION = ((-INF, 0.0),)
_LN_EQ = math.log1p(EQUAL_WITHIN)
EQUAL = Criterion(paper=(0.0, 0.0), null=((-INF, -_LN_EQ), (_LN_EQ, INF)))
_EQUAL_NULL = f"differ by {EQUAL_WITHIN:.0%} or more"
_REL = "mean over phi of ln(a/b)"
_OURS = "needed error from our value (the paper states no size)"


def equal_to_mono(inp: Inputs, family: str, alpha: float) -> Estimate:
    rheo = inp.rheology
    return equal_to(inp, select.one_case(rheo, family, alpha=alpha), select.one_case(rheo, "mono"))


#: statements that do not depend on the tier's grid ("{phi}" is the claims' phi)
PAPER_CLAIMS = (
    Claim("eta_r reduction from mono at the zeta minimum, delta=4, phi={phi:.2f}", "> 0.90",
          "no reduction", Criterion((0.90, 1.0), NO_REDUCTION),
          partial(reduction_at_minimum, delta=4), "lowest bidisperse point of the curve",
          key="reduction_min_d4"),
    Claim("eta_r reduction from mono, normal_a0.20, phi={phi:.2f}", "~0.50", "no reduction",
          Criterion((0.50, 0.50), NO_REDUCTION, tol=0.10),
          partial(reduction_of, family="normal", alpha=0.20), "1 - eta_r / eta_r(mono)",
          key="reduction_normal_a0.20"),
    Claim("eta_r reduction from mono, lognormal_a0.30, phi={phi:.2f}", "~0.75", "no reduction",
          Criterion((0.75, 0.75), NO_REDUCTION, tol=0.10),
          partial(reduction_of, family="lognormal", alpha=0.30), "1 - eta_r / eta_r(mono)",
          key="reduction_lognormal_a0.30"),
    Claim("lognormal_a0.30 below normal_a0.20 (similar a_max/a_min), phi={phi:.2f}",
          "log-normal lower", "equal", Criterion((0.0, INF), NO_REDUCTION, size=0.25),
          partial(lower_than, low=("lognormal", 0.30), high=("normal", 0.20)),
          "(eta_normal - eta_lognormal) / eta_mono; size 0.25 from the paper's ~0.75 and "
          "~0.50 reductions", key="lognormal_below_normal"),
    *(Claim(f"{fam}_a{a:.2f} eta_r within error of mono", "within error bars", _EQUAL_NULL,
            EQUAL, partial(equal_to_mono, family=fam, alpha=a), _REL,
            key=f"equal_mono_{fam}_a{a:.2f}")
      for fam in ("normal", "lognormal") for a in (0.05, 0.10)),
    Claim("Maron-Pierce phi_m of the monodisperse suspension", "0.624",
          f"frictionless random close packing ({PHI_RCP:g})",
          Criterion((0.624, 0.624), ((PHI_RCP, INF),), tol=0.01),
          partial(phi_m_of, family="mono"), "tolerance 0.01", key="phi_m_mono"),
)


def delta_claims(deltas, zeta_phi_m: float = ZETA_PHI_M) -> list[Claim]:
    """Statements over the size ratios ``deltas`` of the tier (paper 2, 3, 4)."""
    ds = ", ".join(f"{d:g}" for d in deltas)
    zmin = Criterion((0.65, 0.70), ((-INF, 0.5), (1.0, INF)), tol=0.05)
    return [
        *(Claim(f"zeta at the eta_r minimum, delta={d:g}, phi={{phi:.2f}}", "0.65-0.70",
                "minimum at zeta <= 0.5 (the paper's marked line) or none inside (0, 1)",
                zmin, partial(zeta_of_minimum, delta=d),
                "vertex of the parabola in ln eta_r fitted within 0.15 of the lowest point, "
                "interval of redrawn vertices; tolerance 0.05",
                key=f"zeta_min_d{d:g}")
          for d in deltas),
        Claim(f"minimum eta_r falls with delta ({ds}), phi={{phi:.2f}}",
              "more pronounced at higher delta", "no change with delta",
              Criterion((0.0, INF), NO_REDUCTION), partial(minimum_deepens, deltas=tuple(deltas)),
              "weakest rise of the reduction at the minimum between successive delta; " + _OURS,
              key="minimum_deepens"),
        Claim(f"phi_m rises with delta at zeta={zeta_phi_m:g}", "increases",
              "phi_m independent of delta", Criterion((0.0, INF), ((-INF, 0.0),)),
              partial(phi_m_rises, deltas=tuple(deltas), zeta=zeta_phi_m),
              "weakest rise between successive delta; " + _OURS, key="phi_m_rises"),
    ]


def pair_claims(rheology: xr.Dataset) -> list[Claim]:
    """Polydisperse cases vs their equivalent bidisperse systems at the same N (eta_r, N2,
    Pi) and finite-size repeats vs their base case, for the pairs the dataset has."""
    out = []
    for fam in ("normal", "lognormal"):
        for poly in select.cases(rheology, fam, repeats=True):
            alpha = float(rheology["alpha"].sel(case=poly))
            n = float(rheology["n_particles"].sel(case=poly))
            eq = select.one_case(rheology, f"eqbi_{fam}", alpha=alpha, n_particles=n)
            if eq is not None:
                out += [Claim(f"{poly} vs {eq}: {q} difference", "excellent agreement",
                              _EQUAL_NULL, EQUAL, partial(equal_to, a=poly, b=eq, quantity=q),
                              _REL, key=f"equivalent_{poly}_{q}") for q in ("eta_r", "N2", "Pi")]
    for rep, base in select.repeats(rheology):
        n = int(float(rheology["n_particles"].sel(case=rep)))
        out.append(Claim(f"{rep} vs {base}: eta_r difference at N={n}",
                         "insensitive to N (2000 vs 1000)", _EQUAL_NULL, EQUAL,
                         partial(equal_to, a=rep, b=base), _REL, key=f"finite_size_{rep}"))
    return out


def collapse_claim(tolerance: float = 0.15) -> Claim:
    """The phi/phi_m collapse with a largest spread ``tolerance`` in ln eta_r."""
    return Claim("collapse of eta_r on phi/phi_m: excess variance of ln eta_r about "
                 "(1 - phi/phi_m)^-2", "largely collapsing",
                 f"no collapse (spread beyond noise > {tolerance:g} in ln eta_r)",
                 Criterion((-INF, tolerance**2), ((tolerance**2, INF),)), collapse_excess,
                 "mean of residual^2 less the noise's share, over the curves of figures 5b and 7 "
                 "(bidisperse at zeta 0.65, normal, log-normal); " + _OURS, key="collapse")


def definitions(rheology: xr.Dataset, deltas=(2, 3, 4), collapse_tolerance: float = 0.15
                ) -> list[Claim]:
    """Every claim tested on ``rheology``, in table order."""
    zeta_rows = delta_claims(deltas)
    return [*zeta_rows[:-1], *PAPER_CLAIMS[:-1], *pair_claims(rheology), PAPER_CLAIMS[-1],
            zeta_rows[-1], collapse_claim(collapse_tolerance)]


def planned_in(key: str, verdict: str, plans: dict[str, str], table_keys=()) -> str:
    """Where an undecided claim is planned: ``plans`` maps a tier's name to the claim keys
    its campaign names (:func:`polysusp.analysis.campaign.claim_keys`), matched at any N
    (``equivalent_normal_a0.20_N400_eta_r`` plans ``equivalent_normal_a0.20_eta_r``) unless
    the planned key is itself a row of this table (``table_keys``): then that row is the
    claim, and another N of it is not planned by it. '' for a decided claim,
    :data:`NOT_PLANNED` if no tier names it."""
    if verdict in ("reproduced", "contradicted"):
        return ""
    table_keys = set(table_keys)
    found = [(t, k) for t, keys in plans.items() for k in keys
             if k == key or (k not in table_keys and _at_any_n(k) == _at_any_n(key))]
    return "; ".join(f"{t} (target claim_{k})" for t, k in found) or NOT_PLANNED


def _at_any_n(key: str) -> str:
    """A claim key without its cases' particle numbers (``_N400``): a tier that decides a
    claim at another N plans it too. A final ``_N2`` (the quantity of an equivalence row)
    goes as well, on both sides alike, so it still matches only N2 rows."""
    return re.sub(rf"{N_SUFFIX}(?=_|$)", "", key)


def claims_table(rheo: xr.Dataset, fits: xr.Dataset, phi: float = 0.6, deltas=(2, 3, 4),
                 collapse_tolerance: float = 0.15, extra=(), plans=None) -> list[dict]:
    """All claim rows (module docstring); ``extra``: more :class:`Claim` entries;
    ``plans``: tier name -> the claim keys its campaign names (column ``planned_in``)."""
    inputs = Inputs(rheo, fits, phi)
    claims = definitions(rheo, deltas, collapse_tolerance) + list(extra)
    rows = [c.row(inputs) for c in claims]
    keys = [r["key"] for r in rows]
    for r in rows:
        r["planned_in"] = planned_in(r["key"], r["verdict"], plans or {}, keys)
    assert all(r["verdict"] in VERDICTS for r in rows)
    return rows


def claim_row(rheo: xr.Dataset, fits: xr.Dataset, key: str, phi: float = 0.6,
              deltas=(2, 3, 4), collapse_tolerance: float = 0.15, plans=None, extra=()) -> dict:
    """The row of the claim ``key`` computed on ``rheo`` and ``fits`` (the runs of the groups
    that decide it; ``extra``: more :class:`Claim` entries, as in :func:`claims_table`);
    UserError naming the keys there are if the data have no such claim."""
    rows = claims_table(rheo, fits, phi, deltas, collapse_tolerance, extra=extra, plans=plans)
    for r in rows:
        if r["key"] == key:
            return r
    raise UserError(f"claim {key!r} cannot be formed from these runs; claims they give: "
                    f"{', '.join(r['key'] for r in rows)}")


def counts(verdicts) -> dict[str, int]:
    """Number of claims per verdict, in the order of :data:`VERDICTS`."""
    verdicts = [str(v) for v in verdicts]
    return {v: verdicts.count(v) for v in VERDICTS}


def write_claims(rows: list[dict], csv_path: str, tex_path: str) -> None:
    """Write the claims as CSV (columns :data:`COLUMNS`) and as a LaTeX tabular."""
    import csv
    import io

    from ..files import write_text

    buf = io.StringIO(newline="")
    w = csv.DictWriter(buf, fieldnames=COLUMNS)
    w.writeheader()
    for r in rows:
        w.writerow({**r, "our_value": f"{r['our_value']:.4g}", "error": f"{r['error']:.2g}",
                    "needed_error": f"{r['needed_error']:.2g}",
                    "decision_error": f"{r['decision_error']:.2g}"})
    write_text(csv_path, buf.getvalue())
    write_text(tex_path, claims_tex(rows))


def _num(x, fmt: str) -> str:
    return "--" if not np.isfinite(x) else format(x, fmt)


def claims_tex(rows: list[dict]) -> str:
    """LaTeX tabular: claim, paper value, null, ours, error, needed error, verdict."""
    lines = [r"\begin{tabular}{lllllll}", r"\hline",
             r"Claim & Paper & Null & Ours & Error & Needed & Verdict \\", r"\hline"]
    for r in rows:
        lines.append(f"{tex_escape(r['claim'])} & {tex_escape(r['paper_value'])} & "
                     f"{tex_escape(r['null'])} & "
                     f"{_num(r['our_value'], '.3g')} & {_num(r['error'], '.2g')} & "
                     f"{_num(r['needed_error'], '.2g')} & {r['verdict']} \\\\")
    lines += [r"\hline", r"\end{tabular}", ""]
    return "\n".join(lines)
