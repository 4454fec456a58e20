"""Paper figure "Histograms of a) normal distribution and b) log-normal distribution with
alpha = 0.2 plotted with those of the bidisperse systems considered 'statistically equivalent'
(Table 2). Black lines represent the analytical form of the probability density"
(Pednekar et al. 2018, Fig. fgr).

``prepare(psd, eqbi)`` takes, per family, the sampled case (``results/psd/<case>.nc``) and its
equivalent bidisperse set (``eqbi_<case>.nc``) and returns the histogram density [1/<a>] on the
sampling bins, the analytic pdf and the bidisperse number fractions. ``plot`` draws the
histogram and pdf on the left axis (density) and the two bidisperse bars, whose heights are
number fractions, on the right axis (they would dwarf the histogram on a density scale).
"""

from __future__ import annotations

import numpy as np

from ..psd.distributions import FAMILIES, distribution
from ..psd.moments import moments
from . import style

TITLES = {"normal": "normal", "lognormal": "log-normal"}


def prepare(psd: dict, eqbi: dict, n_points: int = 601) -> dict:
    """Per family: histogram (edges, density), pdf curve, bidisperse bars and moments."""
    out = {}
    for family in FAMILIES:
        if family not in psd:
            continue
        ds, eq = psd[family], eqbi[family]
        r = ds["radius"].values
        edges = ds["bin_edges"].values
        counts, _ = np.histogram(r, bins=edges)
        density = counts / (r.size * np.diff(edges))
        dist = distribution(family, float(ds.attrs["alpha_target"]))
        a = np.linspace(max(0.0, edges[0] - 0.25), edges[-1] + 0.25, n_points)
        rb = eq["radius"].values
        a_s, a_l = float(rb.min()), float(rb.max())
        m = moments(r)
        out[family] = {
            "edges": edges, "density": density, "a": a, "pdf": dist.pdf(a),
            "bars": np.array([a_s, a_l]),
            "fractions": np.array([np.mean(rb == a_s), np.mean(rb == a_l)]),
            "n": int(r.size), "alpha_target": dist.alpha, "alpha": m["alpha"],
            "skewness": m["skewness"], "delta": a_l / a_s, "zeta": float(eq.attrs["zeta"]),
        }
    return out


def plot(prepared: dict, out_pdf, out_png) -> None:
    """Two panels (a: normal, b: log-normal): histogram, analytic pdf, equivalent bidisperse bars."""
    fig, axes = style.figure(ncols=2, width=style.DOUBLE_COLUMN * 0.85, aspect=0.8)
    bar_color = style.series_color(1)
    for i, (ax, family) in enumerate(zip(axes, FAMILIES, strict=True)):
        p = prepared.get(family)
        style.panel_label(ax, f"{'ab'[i]})")
        ax.set_title(TITLES[family])
        ax.set_xlabel(style.label("radius"))
        ax.set_ylabel(style.label("pdf"))
        if p is None:
            continue
        ax.tick_params(which="both", right=False)
        ax.stairs(p["density"], p["edges"], fill=True, color=style.series_color(0), alpha=0.45,
                  label="sample")
        ax.stairs(p["density"], p["edges"], color=style.series_color(0), linewidth=0.8)
        ax.plot(p["a"], p["pdf"], color="k", label="analytic")
        width = float(np.median(np.diff(p["edges"])))
        ax2 = ax.twinx()
        ax2.bar(p["bars"], p["fractions"], width=width, color=bar_color, alpha=0.75,
                edgecolor=bar_color, label="equiv. bidisperse")
        ax2.set_ylim(0, 1)
        ax2.set_ylabel("number fraction (bidisperse)", color=bar_color)
        ax2.tick_params(axis="y", which="both", colors=bar_color, left=False)
        ax.set_ylim(0, 1.6 * max(p["density"].max(), p["pdf"].max()))
        ax.set_xlim(p["a"][0], p["a"][-1])
        ax.text(0.04, 0.86,
                rf"$N = {p['n']}$" "\n" rf"$\alpha = {p['alpha']:.3f}$, $S = {p['skewness']:.2f}$" "\n"
                rf"$\delta = {p['delta']:.2f}$, $\zeta = {p['zeta']:.2f}$",
                transform=ax.transAxes, ha="left", va="top", fontsize=7)
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = ax2.get_legend_handles_labels()
        ax.legend(h1 + h2, l1 + l2, loc="upper right", fontsize=6.5)
    style.save_figure(fig, out_pdf, out_png)
