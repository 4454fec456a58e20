"""Validation of the map's prediction on the campaign's own polydisperse cases.

For every polydisperse case (``normal_a*``, ``lognormal_a*``, with or without ``_N``) the
sampled radii (``results/psd/<case>.nc``) give alpha, S and the equivalent bidisperse
system; the map gives the predicted phi_m with its error; the case's own Maron-Pierce fit
gives the simulated phi_m. ``z = (predicted - simulated) / sqrt(predicted_err^2 +
simulated_err^2)``. The paper's claim (Pednekar et al. 2018, Sec. IV.B) is that a
polydisperse suspension has the phi_m of its equivalent bidisperse one; the claims table
tests it per case with three-valued verdicts (:func:`predicted_claims`).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd
import xarray as xr

from ..analysis.phi_m_map import PhiMMap
from ..errors import UserError
from .estimates import estimate
from .reader import particles

COLUMNS = ("case", "predicted", "predicted_err", "simulated", "simulated_err", "z")
EXTRA = ("simulated_dof", "alpha", "skewness", "delta", "zeta", "phi_m_desmond_weeks", "phi_m_friction_scaled",
         "status")


def predict_cases(fits: xr.Dataset, map_ds: xr.Dataset, radii: dict) -> pd.DataFrame:
    """One row per case of ``radii`` ({case: radius array [<a>]}): the columns of
    :data:`COLUMNS` then :data:`EXTRA`. Empty cells (NaN in the frame) where a value cannot
    be had; ``status`` says why (``ok``, ``no simulated fit``, ``outside the map``)."""
    phi_map = PhiMMap.from_dataset(map_ds)
    attrs = dict(map_ds.attrs)
    fit_cases = [str(c) for c in fits["case"].values]
    rows = []
    for case in sorted(radii):
        row = {k: math.nan for k in COLUMNS + EXTRA}
        row["case"] = case
        status = []
        try:
            r = estimate(particles(radii[case]), phi_map, attrs)
        except UserError as exc:
            r = estimate(particles(radii[case]), None)
            status.append("outside the map" if "outside the phi_m map" in str(exc) else str(exc))
        row.update(alpha=r["alpha"], skewness=r["skewness"], delta=r["delta"], zeta=r["zeta"],
                   phi_m_desmond_weeks=r["phi_m_desmond_weeks"])
        if r["phi_m"] is not None:
            row.update(predicted=r["phi_m"], predicted_err=r["phi_m_err"],
                       phi_m_friction_scaled=r["phi_m_friction_scaled"])
        if case in fit_cases:
            i = fit_cases.index(case)
            pm, pe = float(fits["phi_m"].values[i]), float(fits["phi_m_err"].values[i])
            if np.isfinite(pm) and np.isfinite(pe):
                dof = float(fits["phi_m_dof"].values[i]) if "phi_m_dof" in fits else math.inf
                row.update(simulated=pm, simulated_err=pe, simulated_dof=dof)
        if not np.isfinite(row["simulated"]):
            status.append("no simulated fit (fewer phi than fit_min_points)")
        if np.isfinite(row["predicted"]) and np.isfinite(row["simulated"]):
            row["z"] = (row["predicted"] - row["simulated"]) / math.hypot(
                row["predicted_err"], row["simulated_err"])
        row["status"] = "; ".join(status) or "ok"
        rows.append(row)
    return pd.DataFrame(rows, columns=list(COLUMNS + EXTRA))


def write_table(df: pd.DataFrame, path) -> None:
    """CSV with empty cells for missing values (never the text NaN)."""
    from ..files import write_text

    write_text(path, df.to_csv(index=False, float_format="%.6g", na_rep=""))


#: the claim of one case in the claims table (:func:`predicted_claims`)
PREDICTION_CLAIM = "phi_m of {case} predicted from its size distribution"
_PREDICTION_RE = re.compile("^" + re.escape(PREDICTION_CLAIM).replace(r"\{case\}", "(.+)") + "$")


def prediction_case(claim: str) -> str | None:
    """The case of a claims-table statement made by :func:`predicted_claims`, else None."""
    m = _PREDICTION_RE.match(str(claim))
    return m.group(1) if m else None


#: claims-table key of the prediction claim of a case (:func:`predicted_claims`)
PREDICTION_KEY = "predicted_phi_m_"


def prediction_key_case(key: str) -> str | None:
    """The case whose predicted phi_m the claim ``key`` tests, else None."""
    if not key.startswith(PREDICTION_KEY):
        return None
    return key[len(PREDICTION_KEY):] or None


#: a prediction that misses the case's own phi_m by this much or more is useless: at
#: phi/phi_m = 0.95 an error of 0.01 in phi_m moves eta_r = (1 - phi/phi_m)^-2 by about 40 %
PHI_M_USEFUL = 0.01


def predicted_claims(df: pd.DataFrame) -> list:
    """One claims-table entry per polydisperse case of ``df`` (:func:`predict_cases`): the
    paper's "phi_m follows from the size distribution" as predicted - simulated phi_m, with
    three-valued verdicts (polysusp.analysis.verdict): reproduced when the interval (Student
    t with the fit's degrees of freedom ``simulated_dof``; the map's error counted as normal)
    holds 0 and stays inside +-:data:`PHI_M_USEFUL`, contradicted when it excludes 0."""
    from ..analysis.claims import Claim, Estimate
    from ..analysis.verdict import INF, Criterion
    from ..stats import welch_dof

    test = Criterion(paper=(0.0, 0.0), null=((-INF, -PHI_M_USEFUL), (PHI_M_USEFUL, INF)))
    claims = []
    for r in df.itertuples(index=False):
        d = float(r.predicted) - float(r.simulated)
        err = math.hypot(float(r.predicted_err), float(r.simulated_err))
        sdof = float(getattr(r, "simulated_dof", INF))
        dof = welch_dof([float(r.predicted_err), float(r.simulated_err)],
                        [INF, 0.0 if math.isnan(sdof) else sdof])
        est = Estimate(d if math.isfinite(d) else math.nan, err if math.isfinite(err) else math.nan,
                       dof=dof)
        claims.append(Claim(
            claim=PREDICTION_CLAIM.format(case=r.case),
            paper_value="phi_m of the equivalent bidisperse system",
            null=f"prediction off by {PHI_M_USEFUL:g} or more",
            test=test, compute=lambda inp, est=est: est,
            how="predicted (map of bidisperse Maron-Pierce fits at the equivalent delta, zeta) "
                "minus the case's own fit", key=f"{PREDICTION_KEY}{r.case}"))
    return claims


def case_claims(fits: xr.Dataset, rheology: xr.Dataset, radii: dict) -> list:
    """The prediction claims of the cases of ``radii`` ({case: radius array [<a>]}) with
    the map built from ``fits`` and ``rheology`` themselves (the runs of one claim target;
    :func:`polysusp.analysis.phi_m_map.build_map`)."""
    from ..analysis.phi_m_map import build_map

    return predicted_claims(predict_cases(fits, build_map(fits, rheology), radii))


def read_table(path) -> pd.DataFrame:
    """The table written by :func:`write_table` (empty cells as NaN)."""
    from ..files import InputFileError

    try:
        df = pd.read_csv(path)
    except (OSError, ValueError) as exc:
        raise InputFileError(f"prediction table {path} cannot be read ({exc}); delete it and "
                             "run snakemake again to regenerate it") from None
    missing = [c for c in COLUMNS if c not in df.columns]
    if missing:
        raise InputFileError(f"prediction table {path} has no column {', '.join(missing)}; "
                             "delete it and run snakemake again to regenerate it")
    return df


def plot(df: pd.DataFrame, map_ds: xr.Dataset, pdf, png=None) -> None:
    """(a) the map with its nodes and the cases' equivalent points; (b) predicted against
    simulated phi_m with both errors, the line of equality."""
    from ..figures.style import figure, figure_note, panel_label, save_figure

    fig, (ax1, ax2) = figure(ncols=2)
    dg, zg = map_ds["delta_grid"].values, map_ds["zeta_grid"].values
    grid = map_ds["phi_m_grid"].values
    im = ax1.pcolormesh(zg, dg, grid, shading="nearest", cmap="viridis")
    fig.colorbar(im, ax=ax1, label=r"$\phi_m$ (map)")
    node_bi = map_ds["source_case"].values.astype(str) != "mono"
    ax1.plot(map_ds["zeta"].values[node_bi], map_ds["delta"].values[node_bi], "o", mfc="none",
             mec="w", ms=4, label="bidisperse fits")
    ax1.plot(map_ds["zeta"].values[~node_bi], map_ds["delta"].values[~node_bi], "s", mfc="none",
             mec="0.8", ms=3, label="mono (edges)")
    ax1.plot(df["zeta"], df["delta"], "x", color="C3", ms=4, label="polydisperse cases")
    ax1.set_xlabel(r"$\zeta$")
    ax1.set_ylabel(r"$\delta$")
    ax1.set_yscale("log")
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    ax1.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 1.25, 1.5, 2.0, 3.0, 4.0)))
    ax1.yaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
    ax1.yaxis.set_minor_formatter(NullFormatter())
    ax1.legend(loc="upper right", fontsize=6)
    panel_label(ax1, "(a)", color="w")
    ok = df["predicted"].notna() & df["simulated"].notna()
    notes = []
    if ok.any():
        d = df[ok]
        ax2.errorbar(d["simulated"], d["predicted"], xerr=d["simulated_err"],
                     yerr=d["predicted_err"], fmt="o", ms=3, capsize=2, color="C0")
        for r in d.itertuples(index=False):
            ax2.annotate(r.case, (r.simulated, r.predicted), fontsize=5, xytext=(3, 3),
                         textcoords="offset points")
        # the error bars inside the frame, with a margin
        lo = float(min((d["simulated"] - d["simulated_err"]).min(),
                       (d["predicted"] - d["predicted_err"]).min())) - 0.005
        hi = float(max((d["simulated"] + d["simulated_err"]).max(),
                       (d["predicted"] + d["predicted_err"]).max())) + 0.005
        ax2.plot([lo, hi], [lo, hi], "k--", lw=0.8)
        ax2.set_xlim(lo, hi)
        ax2.set_ylim(lo, hi)
    else:
        ax2.text(0.5, 0.5, "no case with both a prediction and a fit", ha="center",
                 va="center", transform=ax2.transAxes, fontsize=7)
    missing = df.loc[~ok, "case"].tolist()
    if missing:
        notes.append(f"not compared: {', '.join(missing)} (see status in phi_m_predicted.csv)")
    ax2.set_xlabel(r"$\phi_m$ fitted to the case's simulations")
    ax2.set_ylabel(r"$\phi_m$ predicted from its radii (map)")
    panel_label(ax2, "(b)")
    figure_note(fig, notes)
    save_figure(fig, pdf, png)
