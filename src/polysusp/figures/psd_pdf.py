"""Paper figure "Probability density functions for a) normal and b) log-normal distributions
for different polydispersity (alpha)" (Pednekar et al. 2018, Fig. polypdf).

``prepare(alphas)`` evaluates the analytic (untruncated) Table 1 pdfs [1/<a>] on a radius grid
[<a>]; ``plot(prepared, out_pdf, out_png)`` draws one panel per family.
"""

from __future__ import annotations

import numpy as np

from ..psd.distributions import FAMILIES, distribution
from . import style

TITLES = {"normal": "normal", "lognormal": "log-normal"}


def prepare(alphas: dict, a_min: float = 0.2, a_max: float = 2.2, n_points: int = 1001) -> dict:
    """Pdf curves: ``{"a": grid, "curves": {family: [(alpha, pdf), ...]}}`` (alpha ascending)."""
    a = np.linspace(a_min, a_max, n_points)
    curves = {}
    for family in FAMILIES:
        curves[family] = [(float(al), distribution(family, al).pdf(a)) for al in sorted(alphas.get(family, []))]
    return {"a": a, "curves": curves}


def plot(prepared: dict, out_pdf, out_png) -> None:
    """Two panels, a) normal and b) log-normal, one curve per alpha."""
    fig, axes = style.figure(ncols=2, width=style.DOUBLE_COLUMN * 0.85, aspect=0.8)
    a = prepared["a"]
    for i, (ax, family) in enumerate(zip(axes, FAMILIES, strict=True)):
        for j, (alpha, pdf) in enumerate(prepared["curves"][family]):
            ax.plot(a, pdf, color=style.series_color(j), label=rf"$\alpha = {alpha:.2f}$")
        ax.set_xlim(a[0], a[-1])
        ax.set_ylim(bottom=0)
        ax.set_xlabel(style.label("radius"))
        ax.set_ylabel(style.label("pdf"))
        style.panel_label(ax, f"{'ab'[i]})")
        ax.set_title(TITLES[family])
        if prepared["curves"][family]:
            ax.legend(loc="upper right")
    style.save_figure(fig, out_pdf, out_png)
