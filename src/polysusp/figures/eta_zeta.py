"""Figure 2: relative viscosity (log scale) of bidisperse suspensions against zeta.

Input: ``rheology.nc``. One curve per size ratio delta (default 2, 3, 4) at one phi
(default 0.6); the monodisperse case closes each curve at zeta = 0 and 1 (size invariance of
non-colloidal suspensions: all-small and all-large are the same monodisperse suspension).
The zeta = 0.5 line is marked. Error bars: standard error over seeds (``eta_r_err``).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..analysis.select import zeta_curve
from . import select, style


def curve(ds: xr.Dataset, delta: float, phi: float, quantity: str = "eta_r",
          with_mono: bool = True) -> dict:
    """zeta, value, err, case of the bidisperse cases of one delta at one phi, closed by
    mono at zeta = 0 and 1 (:func:`polysusp.analysis.select.zeta_curve`: one point per zeta,
    finite-size repeats left out)."""
    return zeta_curve(ds, delta, phi, quantity, with_mono)


def prepare(rheology: xr.Dataset, deltas=(2, 3, 4), phi: float = 0.6) -> dict:
    """Curves of eta_r against zeta for each delta at ``phi`` (or the nearest lower phi the
    tier has, with a note)."""
    select.require(rheology, ("eta_r", "eta_r_err", "mask"), "rheology dataset")
    notes: list[str] = []
    t = select.case_table(rheology)
    bi = [c for c, f in zip(t["case"], t["family"]) if f == "bidisperse"]
    mono = select.mono_case(rheology)
    use_phi = select.pick_phi(rheology, bi + [mono] * (mono is not None), phi, notes,
                              "eta_r(zeta)")
    curves = {}
    for d in deltas:
        c = curve(rheology, d, use_phi) if use_phi is not None else None
        if c is None or not np.any(c["case"] != mono):
            notes.append(f"no bidisperse runs with delta = {d:g}")
            continue
        curves[float(d)] = c
    drawn = sorted({str(case) for c in curves.values() for case in c["case"]})
    layered = select.layered_note(rheology, drawn, [use_phi] if use_phi is not None else [])
    if layered:
        notes.append(layered)
    return {"phi": use_phi, "curves": curves, "notes": notes}


def plot(prepared: dict, out_pdf, out_png) -> None:
    """eta_r (log) against zeta, one marker/colour per delta, dashed zeta = 0.5 line."""
    fig, ax = style.figure()
    for i, (d, c) in enumerate(prepared["curves"].items()):
        ax.errorbar(c["zeta"], c["value"], yerr=c["err"], color=style.series_color(i),
                    marker=style.series_marker(i), capsize=2, label=rf"$\delta = {d:g}$")
    ax.axvline(0.5, color="0.3", lw=1.6, ls="--", zorder=0)
    ax.set_yscale("log")
    ax.set_xlim(-0.03, 1.03)
    ax.set_xlabel(r"$\zeta = \phi_l/\phi$")
    ax.set_ylabel(style.label("eta_r"))
    if prepared["phi"] is not None:
        ax.set_title(rf"$\phi = {prepared['phi']:g}$")
    if prepared["curves"]:
        ax.legend()
    style.figure_note(fig, prepared["notes"])
    style.save_figure(fig, out_pdf, out_png)


def make(rheology: str, out_pdf: str, out_png: str, **options) -> dict:
    """Read ``rheology.nc``, prepare and plot; returns the prepared data."""
    return style.make_from_dataset(rheology, prepare, plot, out_pdf, out_png, **options)
