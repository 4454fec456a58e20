"""The paper's statements as numbers: rheology + fits -> claims table (csv and LaTeX).

Every row has ``claim``, ``paper_value`` (text as stated in Pednekar et al. 2018),
``our_value``, ``error`` (one standard error; NaN if not applicable), ``agrees`` (yes / no /
n/a when the data needed are missing in this tier) and ``criterion`` (the test applied).
Reductions are ``1 - eta_r / eta_r(mono)`` at the same phi. "Within error" compares with the
combined standard error sqrt(e1^2 + e2^2): z = |difference| / combined error, and a set of
points agrees if the RMS of z over the phi values is <= 2. Orderings (minimum eta_r falling
with delta, phi_m rising with delta, log-normal below normal) agree when the point estimates
are ordered as in the paper; the value is the smallest step in combined errors.

Rows: zeta of the eta_r minimum per delta (paper 0.65-0.70; parabola in ln eta_r through the
lowest grid point and its neighbours, error by Monte Carlo); reduction at that minimum for the
largest delta (> 0.90); reductions of normal 0.2 (~0.50) and log-normal 0.3 (~0.75); alpha
<= 0.1 within error of mono; each polydisperse case vs its equivalent bidisperse system
(eta_r, N2, Pi); N-suffixed repeats vs the default N; mono phi_m (0.624); phi_m rising with
delta at zeta 0.65; the RMS of the phi/phi_m collapse.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import xarray as xr

from .aggregate import layered_points

COLUMNS = ("claim", "paper_value", "our_value", "error", "agrees", "criterion")


def _row(claim, paper, value, error, agrees, criterion):
    if value is None or not np.isfinite(value):
        agrees_s = "n/a"
        value = math.nan
    else:
        agrees_s = "yes" if agrees else "no"
    return {"claim": claim, "paper_value": paper, "our_value": float(value),
            "error": float(error) if error is not None else math.nan, "agrees": agrees_s,
            "criterion": criterion}


def _point(rheo, case, phi, name="eta_r"):
    """(value, err) of a case at phi, or (nan, nan) if not simulated."""
    if case not in rheo["case"].values:
        return math.nan, math.nan
    phis = rheo["phi"].values
    j = np.flatnonzero(np.isclose(phis, phi, atol=1e-6))
    if j.size == 0 or not bool(rheo["mask"].sel(case=case).values[j[0]]):
        return math.nan, math.nan
    return (float(rheo[name].sel(case=case).values[j[0]]),
            float(rheo[name + "_err"].sel(case=case).values[j[0]]))


def _mono_case(rheo):
    return "mono" if "mono" in rheo["case"].values else None


def zeta_curve(rheo: xr.Dataset, delta: float, phi: float):
    """zeta (with 0 and 1 from mono), eta_r, err of the bidisperse cases of one delta at phi."""
    zs, vs, es = [], [], []
    fam = rheo["family"].values
    for i, c in enumerate(rheo["case"].values):
        if fam[i] == "bidisperse" and np.isclose(float(rheo["delta"].values[i]), delta) \
                and not str(c).count("_N"):
            v, e = _point(rheo, c, phi)
            if np.isfinite(v):
                zs.append(float(rheo["zeta"].values[i]))
                vs.append(v)
                es.append(e)
    vm, em = _point(rheo, "mono", phi)
    if np.isfinite(vm):
        zs += [0.0, 1.0]
        vs += [vm, vm]
        es += [em, em]
    o = np.argsort(zs)
    return np.array(zs)[o], np.array(vs)[o], np.array(es)[o]


def zeta_min(z, v, e, n_draws: int = 2000, seed: int = 0) -> tuple[float, float]:
    """zeta of the viscosity minimum: vertex of a parabola in ln eta_r through the lowest
    point and its neighbours; error from Monte-Carlo draws of eta_r within its errors."""
    if z.size < 3:
        return math.nan, math.nan

    def vertex(vals):
        i = int(np.argmin(vals))
        i = min(max(i, 1), z.size - 2)
        zz, yy = z[i - 1:i + 2], np.log(vals[i - 1:i + 2])
        c2, c1, _ = np.polyfit(zz, yy, 2)
        if c2 <= 0:
            return float(z[int(np.argmin(vals))])
        return float(np.clip(-c1 / (2 * c2), zz[0], zz[-1]))

    best = vertex(v)
    rng = np.random.default_rng(seed)
    ee = np.where(np.isfinite(e), e, 0.0)
    draws = [vertex(np.maximum(v + ee * rng.standard_normal(v.size), 1e-12 + 0 * v))
             for _ in range(n_draws)]
    return best, float(np.std(draws))


def reduction(v, e, vm, em) -> tuple[float, float]:
    """1 - v/vm with first-order error propagation."""
    r = 1.0 - v / vm
    err = math.sqrt((e / vm) ** 2 + (v * em / vm**2) ** 2)
    return r, err


def rms_z(rheo, case_a, case_b, name="eta_r") -> tuple[float, int]:
    """RMS over common phi of |a - b| / sqrt(ea^2 + eb^2), and the number of phi compared."""
    zs = []
    for phi in rheo["phi"].values:
        va, ea = _point(rheo, case_a, phi, name)
        vb, eb = _point(rheo, case_b, phi, name)
        if np.isfinite(va) and np.isfinite(vb):
            comb = math.hypot(ea, eb)
            zs.append(abs(va - vb) / comb if comb > 0 else math.inf)
    if not zs:
        return math.nan, 0
    return float(np.sqrt(np.mean(np.square(zs)))), len(zs)


def _layered_caution(rheo: xr.Dataset, case: str, phi: float) -> str:
    """'; the <case> reference is layered (S_y = ...)' when it is layered at phi
    (:func:`.aggregate.layered_points`; its eta_r is then lowered), else ''."""
    points = layered_points(rheo, [case], [phi])
    if points:
        return f"; the {case} reference is layered (S_y = {points[0][2]:.0f}), its eta_r lowered"
    return ""


def claims_table(rheo: xr.Dataset, fits: xr.Dataset, phi: float = 0.6,
                 deltas=(2, 3, 4), collapse_tolerance: float = 0.15) -> list[dict]:
    """All claim rows (see module docstring)."""
    rows = []
    vm, em = _point(rheo, "mono", phi)
    caution = _layered_caution(rheo, "mono", phi)
    # 1. zeta at the viscosity minimum, per delta
    minima = {}
    for d in deltas:
        z, v, e = zeta_curve(rheo, d, phi)
        zm, ze = zeta_min(z, v, e)
        ok = np.isfinite(zm) and (0.65 - 2 * ze - 0.05 <= zm <= 0.70 + 2 * ze + 0.05)
        rows.append(_row(f"zeta at the eta_r minimum, delta={d:g}, phi={phi:.2f}",
                         "0.65-0.70", zm, ze, ok,
                         "our value within [0.65, 0.70] widened by 2 errors + 0.05 (grid step)"))
        if z.size:
            i = int(np.argmin(v))
            minima[d] = (v[i], e[i])
    # 2. reduction at the minimum, delta = 4
    dmax = max(deltas)
    if dmax in minima and np.isfinite(vm):
        r, re_ = reduction(*minima[dmax], vm, em)
    else:
        r, re_ = math.nan, math.nan
    rows.append(_row(f"eta_r reduction from mono at the zeta minimum, delta={dmax:g}, "
                     f"phi={phi:.2f}", "> 0.90", r, re_, r + 2 * re_ >= 0.90,
                     "our value + 2 errors >= 0.90" + caution))
    # 3. reduction grows with delta
    ds_ = [d for d in deltas if d in minima]
    if len(ds_) >= 2:
        vals = [minima[d][0] for d in ds_]
        steps = [(vals[k] - vals[k + 1]) / math.hypot(minima[ds_[k]][1], minima[ds_[k + 1]][1])
                 for k in range(len(ds_) - 1)]
        rows.append(_row(f"minimum eta_r falls with delta ({', '.join(f'{d:g}' for d in ds_)})",
                         "more pronounced at higher delta", min(steps), math.nan,
                         min(steps) > 0, "smallest drop between successive delta, in "
                         "combined errors, > 0"))
    # 4. polydisperse reductions
    for case, paper, target in (("normal_a0.20", "~0.50", 0.50), ("lognormal_a0.30", "~0.75", 0.75)):
        v, e = _point(rheo, case, phi)
        r, re_ = reduction(v, e, vm, em) if np.isfinite(v) and np.isfinite(vm) else (math.nan,) * 2
        rows.append(_row(f"eta_r reduction from mono, {case}, phi={phi:.2f}", paper, r, re_,
                         abs(r - target) <= 0.10 + 2 * re_,
                         f"|our - {target:.2f}| <= 0.10 + 2 errors" + caution))
    # 4b. log-normal below normal at similar a_max/a_min (alpha 0.3 vs 0.2)
    vn, en = _point(rheo, "normal_a0.20", phi)
    vl, el = _point(rheo, "lognormal_a0.30", phi)
    z = (vn - vl) / math.hypot(en, el) if np.isfinite(vn) and np.isfinite(vl) else math.nan
    rows.append(_row(f"lognormal_a0.30 below normal_a0.20 (similar a_max/a_min), phi={phi:.2f}",
                     "log-normal lower", z, math.nan, z > 0,
                     "(eta_normal - eta_lognormal) / combined error > 0"))
    # 5. alpha <= 0.1 within error of mono
    for fam in ("normal", "lognormal"):
        for a in (0.05, 0.10):
            case = f"{fam}_a{a:.2f}"
            z, n = rms_z(rheo, case, "mono") if _mono_case(rheo) else (math.nan, 0)
            rows.append(_row(f"{case} eta_r within error of mono ({n} phi)",
                             "within error bars", z, math.nan, z <= 2.0,
                             "RMS over phi of |difference|/combined error <= 2"))
    # 6. polydisperse vs equivalent bidisperse
    for c in rheo["case"].values:
        c = str(c)
        if rheo["family"].sel(case=c).item() in ("normal", "lognormal") and \
                ("eqbi_" + c) in rheo["case"].values:
            for name in ("eta_r", "N2", "Pi"):
                z, n = rms_z(rheo, c, "eqbi_" + c, name)
                rows.append(_row(f"{c} vs eqbi_{c}: {name} difference ({n} phi)",
                                 "excellent agreement", z, math.nan, z <= 2.0,
                                 "RMS over phi of |difference|/combined error <= 2"))
    # 6b. finite size: N-suffixed repeats vs the same case at the default N
    for c in rheo["case"].values:
        c = str(c)
        base = c.rsplit("_N", 1)[0]
        if "_N" in c and base in rheo["case"].values:
            n = int(float(rheo["n_particles"].sel(case=c)))
            z, k = rms_z(rheo, c, base)
            rows.append(_row(f"{c} vs {base}: eta_r difference at N={n} ({k} phi)",
                             "insensitive to N (2000 vs 1000)", z, math.nan, z <= 2.0,
                             "RMS over phi of |difference|/combined error <= 2"))
    # 7. fits: monodisperse phi_m, phi_m rising with delta, collapse spread
    if "mono" in fits["case"].values:
        pm = float(fits["phi_m"].sel(case="mono"))
        pe = float(fits["phi_m_err"].sel(case="mono"))
    else:
        pm = pe = math.nan
    rows.append(_row("Maron-Pierce phi_m of the monodisperse suspension", "0.624", pm, pe,
                     abs(pm - 0.624) <= max(2 * pe, 0.01), "|our - 0.624| <= max(2 errors, 0.01)"))
    pms = []
    for d in deltas:
        c = f"bi_d{d:g}_z0.65"
        if c in fits["case"].values and np.isfinite(fits["phi_m"].sel(case=c)):
            pms.append((float(fits["phi_m"].sel(case=c)), float(fits["phi_m_err"].sel(case=c))))
    if len(pms) >= 2:
        steps = [(pms[k + 1][0] - pms[k][0]) / math.hypot(pms[k][1], pms[k + 1][1])
                 for k in range(len(pms) - 1)]
        val = min(steps)
    else:
        val = math.nan
    rows.append(_row("phi_m rises with delta at zeta=0.65", "increases", val, math.nan,
                     val > 0, "smallest rise between successive delta, in combined errors, > 0"))
    spread = float(fits.attrs.get("collapse_rms_log_residual", math.nan))
    rows.append(_row("collapse of eta_r on phi/phi_m: RMS of ln eta_r residual",
                     "largely collapsing", spread, math.nan, spread <= collapse_tolerance,
                     f"RMS <= {collapse_tolerance}"))
    return rows


def write_claims(rows: list[dict], csv_path: str, tex_path: str) -> None:
    """Write the claims as CSV (columns :data:`COLUMNS`) and as a LaTeX tabular."""
    import csv

    for p in (csv_path, tex_path):
        Path(p).parent.mkdir(parents=True, exist_ok=True)
    with open(csv_path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({**r, "our_value": f"{r['our_value']:.4g}", "error": f"{r['error']:.2g}"})

    def tex(s):
        return (str(s).replace("\\", r"\textbackslash{}").replace("_", r"\_").replace("%", r"\%")
                .replace("~", r"$\sim$").replace(">", r"$>$").replace("<", r"$<$"))

    lines = [r"\begin{tabular}{llllc}", r"\hline",
             r"Claim & Paper & Ours & Error & Agrees \\", r"\hline"]
    for r in rows:
        ours = "--" if not np.isfinite(r["our_value"]) else f"{r['our_value']:.3g}"
        err = "--" if not np.isfinite(r["error"]) else f"{r['error']:.2g}"
        lines.append(f"{tex(r['claim'])} & {tex(r['paper_value'])} & {ours} & {err} & "
                     f"{r['agrees']} \\\\")
    lines += [r"\hline", r"\end{tabular}", ""]
    Path(tex_path).write_text("\n".join(lines))
