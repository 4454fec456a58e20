"""Figure 7: the collapse of figure 5b with the normal and log-normal suspensions added.

Inputs: ``rheology.nc`` and ``maron_pierce.nc``. Every bidisperse case of figure 5 (delta =
2, 3, 4 at zeta = 0.65, and mono) plus every normal and log-normal case (N = 1000; the
``*_N2000`` repeats are left out), each against its own phi/phi_m, with the Maron-Pierce
curve (1 - phi/phi_m)^-2. Error bars as in figure 5.
"""

from __future__ import annotations

import matplotlib as mpl
import xarray as xr

from ..analysis.claims import ZETA_PHI_M
from . import collapse, select, style

FAMILY_MARKERS = {"normal": "o", "lognormal": "s"}


def prepare(rheology: xr.Dataset, fits: xr.Dataset, deltas=(2, 3, 4), zeta: float = ZETA_PHI_M,
            families=("normal", "lognormal")) -> dict:
    """``series`` of figure 5 (``group`` "bidisperse") followed by one series per
    polydisperse case (``group`` = family, with ``alpha``), sorted by family then alpha."""
    base = collapse.bidisperse_series(rheology, fits, deltas=deltas, zeta=zeta)
    for s in base["series"]:
        s["group"] = "bidisperse"
    notes = list(base["notes"])
    t = select.case_table(rheology)
    out = list(base["series"])
    unfitted = []
    for fam in families:
        idx = [i for i in range(t["case"].size)
               if t["family"][i] == fam and not t["repeat"][i]]
        idx.sort(key=lambda i: t["alpha"][i])
        for i in idx:
            s = collapse.series(rheology, fits, select.curve_of(fits, str(t["case"][i])))
            if s["phi"].size == 0:
                continue
            if s["x"] is None:
                unfitted.append(s["case"])
                continue
            name = "log-normal" if fam == "lognormal" else fam
            s.update(group=fam, alpha=float(t["alpha"][i]),
                     label=rf"{name} $\alpha = {t['alpha'][i]:.2f}$")
            out.append(s)
        if not idx:
            notes.append(f"no {fam} suspensions in this tier")
    if unfitted:
        notes.append("no Maron-Pierce fit (not shown): " + ", ".join(unfitted))
    prepared = {"zeta": float(zeta), "series": out, "notes": notes}
    collapse.add_layered_note(rheology, prepared)
    return prepared


def plot(prepared: dict, out_pdf, out_png) -> None:
    """One panel: all series against phi/phi_m; polydisperse coloured by alpha."""
    fig, ax = style.figure(width=style.SINGLE_COLUMN * 1.5, aspect=0.8)
    alphas = [s["alpha"] for s in prepared["series"] if s["group"] != "bidisperse"]
    norm = mpl.colors.Normalize(0.0, max(alphas) if alphas else 1.0)
    cmap = mpl.colormaps["plasma"]
    styles = []
    nb = 0
    for s in prepared["series"]:
        if s["group"] == "bidisperse":
            styles.append({"color": style.series_color(nb), "marker": style.series_marker(nb)})
            nb += 1
        else:
            styles.append({"color": cmap(0.85 * norm(s["alpha"])),
                           "marker": FAMILY_MARKERS.get(s["group"], "v"), "mfc": "none"})
    collapse.draw_collapse(ax, prepared["series"], styles)
    ax.legend(loc="upper left", fontsize=6, ncol=2)
    style.figure_note(fig, prepared["notes"])
    style.save_figure(fig, out_pdf, out_png)


def make(rheology: str, fits: str, out_pdf: str, out_png: str, **options) -> dict:
    """Read the datasets, prepare and plot; returns the prepared data."""
    return style.make_from_dataset((rheology, fits), prepare, plot, out_pdf, out_png,
                                   **options)
