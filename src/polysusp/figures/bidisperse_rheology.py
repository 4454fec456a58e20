"""Figure 3: eta_r, N1, N2 and Pi of bidisperse suspensions against zeta at several phi.

Input: ``rheology.nc``. One size ratio (default delta = 3), one curve per simulated phi
(default: every phi the tier has at or above ``phi_min``), four panels a)-d). The
monodisperse case closes each curve at zeta = 0 and 1. Error bars: ``<q>_err``. A tier
without that delta shows its most frequent delta instead, with a note.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import select, style
from .eta_zeta import curve


def prepare(rheology: xr.Dataset, delta: float = 3, phis=None, phi_min: float = 0.5,
            min_zetas: int = 2) -> dict:
    """``panels[q][phi]`` = curve dict (zeta, value, err, case) for q in eta_r, N1, N2, Pi;
    a phi is drawn only where at least ``min_zetas`` bidisperse zeta values were simulated."""
    for q in select.QUANTITIES:
        select.require(rheology, (q, f"{q}_err"), "rheology dataset")
    notes: list[str] = []
    t = select.case_table(rheology)
    deltas = t["delta"][(t["family"] == "bidisperse") & np.isfinite(t["delta"])]
    if deltas.size and not np.any(np.isclose(deltas, delta)):
        values, counts = np.unique(deltas, return_counts=True)
        notes.append(f"no delta = {delta:g} runs in this tier; shown: delta = "
                     f"{values[np.argmax(counts)]:g}")
        delta = float(values[np.argmax(counts)])
    all_phi = np.asarray(rheology["phi"].values, dtype=float)
    if phis is None:
        phis = [p for p in all_phi if p >= phi_min - 1e-9]
    panels = {q: {} for q in select.QUANTITIES}
    missing, sparse = [], []
    for phi in phis:
        i = select.nearest(all_phi, phi, 1e-6)
        if i is None:
            missing.append(phi)
            continue
        n_bi = int(np.sum(curve(rheology, delta, float(all_phi[i]))["case"]
                          != select.mono_case(rheology)))
        if n_bi == 0:
            missing.append(phi)
            continue
        if n_bi < min_zetas:
            sparse.append(phi)
            continue
        for q in select.QUANTITIES:
            panels[q][float(all_phi[i])] = curve(rheology, delta, float(all_phi[i]), q)
    if missing:
        notes.append(f"no delta = {delta:g} runs at phi = " + ", ".join(f"{p:g}" for p in missing))
    if sparse:
        notes.append(f"phi = {', '.join(f'{p:g}' for p in sparse)} not drawn: fewer than "
                     f"{min_zetas} values of zeta")
    layered = select.layered_note(
        rheology, sorted({str(c) for cv in panels["eta_r"].values() for c in cv["case"]}),
        list(panels["eta_r"]))
    if layered:
        notes.append(layered)
    return {"delta": float(delta), "panels": panels, "notes": notes}


def plot(prepared: dict, out_pdf, out_png) -> None:
    """Four panels (2 x 2): eta_r (log), N1, N2, Pi against zeta; one colour per phi."""
    fig, axes = style.figure(ncols=2, nrows=2)
    for k, (ax, q) in enumerate(zip(axes.flat, select.QUANTITIES)):
        for i, (phi, c) in enumerate(sorted(prepared["panels"][q].items())):
            ax.errorbar(c["zeta"], c["value"], yerr=c["err"], color=style.series_color(i),
                        marker=style.series_marker(i), capsize=2, label=rf"$\phi = {phi:g}$")
        if q == "eta_r":
            ax.set_yscale("log")
        else:
            ax.axhline(0, color="0.6", lw=0.6, zorder=0)
        ax.set_xlim(-0.03, 1.03)
        ax.set_xlabel(style.label("zeta"))
        ax.set_ylabel(style.label(q))
        style.panel_label(ax, "abcd"[k] + ")", x=-0.02, y=1.02, va="bottom", ha="right")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="outside upper center", ncol=len(labels), fontsize=7,
                   title=rf"$\delta = {prepared['delta']:g}$", title_fontsize=8)
    style.figure_note(fig, prepared["notes"])
    style.save_figure(fig, out_pdf, out_png)


def make(rheology: str, out_pdf: str, out_png: str, **options) -> dict:
    """Read ``rheology.nc``, prepare and plot; returns the prepared data."""
    return style.make_from_dataset(rheology, prepare, plot, out_pdf, out_png, **options)
