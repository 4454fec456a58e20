"""Figure 9: eta_r, N1, N2, Pi against polydispersity alpha, with the equivalent bidisperse.

Input: ``rheology.nc``. Eight panels: rows eta_r, N1, N2, Pi; left column normal, right
column log-normal suspensions (N = 1000 cases; ``*_N2000`` repeats left out). One colour per
phi; the polydisperse suspensions solid, their statistically equivalent bidisperse systems
(``eqbi_<family>_a<alpha>``) dashed. The monodisperse case is drawn at alpha = 0 on both
kinds of curve (alpha = 0 is monodisperse). Error bars: ``<q>_err``.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..case import POLY_FAMILIES as FAMILIES
from . import select, style


def curve(ds: xr.Dataset, family: str, quantity: str, phi: float, with_mono: bool = True):
    """alpha, value, err, case of one family at one phi (simulated points, sorted by alpha)."""
    t = select.case_table(ds)
    rows = []
    for i in range(t["case"].size):
        c = str(t["case"][i])
        if t["family"][i] != family or t["repeat"][i]:
            continue
        v, e = select.values(ds, c, quantity, phi)
        if np.isfinite(v):
            rows.append((float(t["alpha"][i]), float(v), float(e), c))
    mono = select.mono_case(ds)
    if with_mono and rows and mono is not None:
        v, e = select.values(ds, mono, quantity, phi)
        if np.isfinite(v):
            rows.append((0.0, float(v), float(e), mono))
    rows.sort(key=lambda r: r[0])
    return {
        "alpha": np.array([r[0] for r in rows], dtype=float),
        "value": np.array([r[1] for r in rows], dtype=float),
        "err": np.array([r[2] for r in rows], dtype=float),
        "case": np.array([r[3] for r in rows], dtype=str),
    }


def prepare(rheology: xr.Dataset, phis=None, phi_min: float = 0.5, with_mono: bool = True):
    """``panels[(q, family)][phi] = {"poly": curve, "eqbi": curve}``, ``phis``, ``notes``."""
    for q in select.QUANTITIES:
        select.require(rheology, (q, f"{q}_err"), "rheology dataset")
    notes: list[str] = []
    all_phi = np.asarray(rheology["phi"].values, dtype=float)
    if phis is None:
        phis = [float(p) for p in all_phi if p >= phi_min - 1e-9]
    panels = {}
    mono = select.mono_case(rheology)
    for q in select.QUANTITIES:
        for fam in FAMILIES:
            d = {}
            for phi in phis:
                if select.nearest(all_phi, phi, 1e-6) is None:
                    continue
                poly = curve(rheology, fam, q, phi, with_mono)
                eqbi = curve(rheology, f"eqbi_{fam}", q, phi, with_mono)
                if np.any(poly["case"] != mono) or np.any(eqbi["case"] != mono):
                    d[float(phi)] = {"poly": poly, "eqbi": eqbi}
            panels[(q, fam)] = d
    for fam in FAMILIES:
        if not panels[("eta_r", fam)]:
            notes.append(f"no {fam} runs in this tier")
        elif not any(np.any(v["eqbi"]["case"] != mono)
                     for v in panels[("eta_r", fam)].values()):
            notes.append(f"no equivalent bidisperse runs of the {fam} cases")
    drawn = sorted({str(c) for fam in FAMILIES for v in panels[("eta_r", fam)].values()
                    for cv in v.values() for c in cv["case"]})
    layered = select.layered_note(rheology, drawn, [float(p) for p in phis])
    if layered:
        notes.append(layered)
    return {"phis": [float(p) for p in phis], "panels": panels, "notes": notes}


def plot(prepared: dict, out_pdf, out_png) -> None:
    """4 x 2 panels a)-h): left normal, right log-normal; solid poly, dashed equivalent."""
    fig, axes = style.figure(ncols=2, nrows=4, width=style.DOUBLE_COLUMN * 0.8, aspect=0.62,
                             sharex="col")
    drawn = sorted({phi for d in prepared["panels"].values() for phi in d})
    colour = {phi: style.series_color(i) for i, phi in enumerate(drawn)}
    for r, q in enumerate(select.QUANTITIES):
        for c, fam in enumerate(FAMILIES):
            ax = axes[r, c]
            for phi, pair in sorted(prepared["panels"][(q, fam)].items()):
                for kind, ls, mk in (("poly", "-", "o"), ("eqbi", "--", "s")):
                    cv = pair[kind]
                    if cv["alpha"].size == 0:
                        continue
                    ax.errorbar(cv["alpha"], cv["value"], yerr=cv["err"], color=colour[phi],
                                ls=ls, marker=mk, mfc="none" if kind == "eqbi" else None,
                                capsize=2, label=rf"$\phi = {phi:g}$" if kind == "poly" else None)
            if q == "eta_r":
                ax.set_yscale("log")
            ax.set_ylabel(style.label(q))
            if r == 0:
                ax.set_title("normal" if fam == "normal" else "log-normal")
            if r == 3:
                ax.set_xlabel(style.label("alpha"))
            style.panel_label(ax, "abcdefgh"[2 * r + c] + ")", x=0.97, y=0.93, ha="right",
                              bbox={"fc": "w", "ec": "none", "pad": 0.5, "alpha": 0.8})
    handles, labels = axes[0, 0].get_legend_handles_labels()
    if not handles:
        handles, labels = axes[0, 1].get_legend_handles_labels()
    if handles:
        from matplotlib.lines import Line2D

        handles += [Line2D([], [], color="k", ls="-"), Line2D([], [], color="k", ls="--")]
        labels += ["polydisperse", "equiv. bidisperse"]
        fig.legend(handles, labels, loc="outside upper center", ncol=min(len(labels), 6),
                   fontsize=7)
    style.figure_note(fig, prepared["notes"])
    style.save_figure(fig, out_pdf, out_png)


def make(rheology: str, out_pdf: str, out_png: str, **options) -> dict:
    """Read ``rheology.nc``, prepare and plot; returns the prepared data."""
    return style.make_from_dataset(rheology, prepare, plot, out_pdf, out_png, **options)
