"""Figure 5: eta_r against phi for bidisperse suspensions, and its collapse against phi/phi_m.

Inputs: ``rheology.nc`` and ``results/fits/maron_pierce.nc`` (phi_m per case). Panel a):
eta_r(phi) of delta = 2, 3, 4 at zeta = 0.65 and of the monodisperse case, with each case's
fitted Maron-Pierce curve eta_r = (1 - phi/phi_m)^-2 (Maron & Pierce 1956, the paper's eq. 4).
Panel b): the same points against phi/phi_m with that one curve. Error bars: ``eta_r_err`` in
eta_r; in phi/phi_m the propagated fit error (phi/phi_m^2) phi_m_err.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..analysis.claims import ZETA_PHI_M
from . import select, style


def maron_pierce(x):
    """Maron-Pierce relative viscosity (1 - x)^-2 at reduced volume fraction x = phi/phi_m."""
    x = np.asarray(x, dtype=float)
    return (1.0 - x) ** -2


def series(rheology: xr.Dataset, fits: xr.Dataset | None, case: str) -> dict:
    """phi, eta_r, err of one case (simulated points only) and, if ``fits`` has the case,
    phi_m, phi_m_err and the reduced fractions x = phi/phi_m with their errors."""
    v, e = select.values(rheology, case, "eta_r")
    phi = np.asarray(rheology["phi"].values, dtype=float)
    ok = np.isfinite(v)
    out = {"case": case, "phi": phi[ok], "value": v[ok], "err": e[ok],
           "phi_m": np.nan, "phi_m_err": np.nan, "x": None, "xerr": None}
    if fits is not None and case in fits["case"].values:
        pm = float(fits["phi_m"].sel(case=case))
        pe = float(fits["phi_m_err"].sel(case=case)) if "phi_m_err" in fits else np.nan
        if np.isfinite(pm):
            out.update(phi_m=pm, phi_m_err=pe, x=out["phi"] / pm,
                       xerr=out["phi"] / pm**2 * (pe if np.isfinite(pe) else 0.0))
    return out


def _bidisperse_cases(rheology, deltas, zeta, tol=0.011):
    t = select.case_table(rheology)
    found, lost = [], []
    for d in deltas:
        keep = (t["family"] == "bidisperse") & np.isclose(t["delta"], d)
        i = select.nearest(np.where(keep, t["zeta"], np.nan), zeta, tol)
        (found if i is not None else lost).append((d, None if i is None else str(t["case"][i])))
    return found, lost


def prepare(rheology: xr.Dataset, fits: xr.Dataset, deltas=(2, 3, 4), zeta: float = ZETA_PHI_M,
            with_mono: bool = True) -> dict:
    """``series``: list of dicts (see :func:`series`) with a ``label``; ``notes`` (including
    the layered points drawn)."""
    out = bidisperse_series(rheology, fits, deltas, zeta, with_mono)
    add_layered_note(rheology, out)
    return out


def add_layered_note(rheology: xr.Dataset, prepared: dict) -> None:
    """Append to ``prepared["notes"]`` the layered points among the drawn ``series``."""
    layered = select.layered_note(rheology, [s["case"] for s in prepared["series"]])
    if layered:
        prepared["notes"].append(layered)


def bidisperse_series(rheology: xr.Dataset, fits: xr.Dataset, deltas=(2, 3, 4),
                      zeta: float = ZETA_PHI_M, with_mono: bool = True) -> dict:
    """Series and notes of :func:`prepare` before the layered note (figure 7 adds series)."""
    select.require(rheology, ("eta_r", "eta_r_err", "mask"), "rheology dataset")
    select.require(fits, ("phi_m",), "Maron-Pierce fit dataset")
    notes: list[str] = []
    out = []
    found, lost = _bidisperse_cases(rheology, deltas, zeta)
    if lost:
        notes.append(f"no bidisperse runs at zeta = {zeta:g} for delta = "
                     + ", ".join(f"{d:g}" for d, _ in lost))
    mono = select.mono_case(rheology)
    if with_mono and mono is not None:
        found = [(1.0, mono)] + found
    elif with_mono:
        notes.append("no monodisperse runs")
    for d, found_case in found:
        case = select.curve_of(fits, found_case)
        s = series(rheology, fits, case)
        if s["phi"].size == 0:
            notes.append(f"{case}: no simulated phi")
            continue
        if s["x"] is None:
            notes.append(f"{case}: no Maron-Pierce fit")
        s["label"] = "monodisperse" if case == mono else rf"$\delta = {d:g}$"
        if case != found_case:  # a larger box stands for the system (select.curve_of)
            s["label"] += f", $N = {float(rheology['n_particles'].sel(case=case)):.0f}$"
        out.append(s)
    return {"zeta": float(zeta), "series": out, "notes": notes}


def draw_collapse(ax, series_list, styles) -> None:
    """Panel of eta_r against phi/phi_m for each series with the Maron-Pierce curve."""
    xmax = 0.0
    for s, st in zip(series_list, styles):
        if s["x"] is None:
            continue
        ax.errorbar(s["x"], s["value"], yerr=s["err"], xerr=s["xerr"], ls="none", capsize=1.5,
                    label=s["label"], **st)
        xmax = max(xmax, float(np.max(s["x"])))
    xmin = min([float(np.min(s["x"])) for s in series_list if s["x"] is not None] or [0.6])
    xs = np.linspace(max(xmin - 0.03, 0.0), max(min(xmax + 0.02, 0.985), 0.9), 200)
    ax.plot(xs, maron_pierce(xs), color="k", lw=1.0, zorder=0,
            label=r"$(1-\phi/\phi_m)^{-2}$")
    ax.set_yscale("log")
    ax.set_xlabel(style.label("phi_over_phi_m"))
    ax.set_ylabel(style.label("eta_r"))


def plot(prepared: dict, out_pdf, out_png) -> None:
    """Two panels: a) eta_r(phi) with fitted curves, b) eta_r(phi/phi_m) with Maron-Pierce."""
    fig, (a, b) = style.figure(ncols=2, nrows=1)
    styles = []
    for i, s in enumerate(prepared["series"]):
        st = {"color": style.series_color(i), "marker": style.series_marker(i)}
        styles.append(st)
        a.errorbar(s["phi"], s["value"], yerr=s["err"], ls="none", capsize=2,
                   label=s["label"], **st)
        if np.isfinite(s["phi_m"]):
            ph = np.linspace(min(s["phi"].min(), 0.4), min(s["phi"].max() + 0.01,
                                                           0.985 * s["phi_m"]), 200)
            a.plot(ph, maron_pierce(ph / s["phi_m"]), color=st["color"], lw=0.9)
    a.set_yscale("log")
    a.set_xlabel(style.label("phi"))
    a.set_ylabel(style.label("eta_r"))
    a.set_title(rf"$\zeta = {prepared['zeta']:g}$")
    draw_collapse(b, prepared["series"], styles)
    for ax, lab in ((a, "a)"), (b, "b)")):
        style.panel_label(ax, lab, x=0.05, y=0.93)
    a.legend(loc="lower right", fontsize=7)
    # the collapsed points rise from lower left to upper right: the upper left is free
    b.legend(loc="upper left", bbox_to_anchor=(0.02, 0.88), fontsize=7)
    style.figure_note(fig, prepared["notes"])
    style.save_figure(fig, out_pdf, out_png)


def make(rheology: str, fits: str, out_pdf: str, out_png: str, **options) -> dict:
    """Read the datasets, prepare and plot; returns the prepared data."""
    return style.make_from_dataset((rheology, fits), prepare, plot, out_pdf, out_png,
                                   **options)
