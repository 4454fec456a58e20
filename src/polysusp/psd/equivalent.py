"""The equivalent bidisperse case of a polydisperse case, as a radius set (``eqbi_<case>``).

By default the bidisperse system matches the *analytic* alpha and S of the distribution, as
the paper does (Sec. IV.B: "the associated skewness ... calculated by substituting mu and
sigma in the expressions in Table 1"); ``source="sample"`` matches the moments of the kept
radius sample instead. The radius set has the integer number of large particles whose volume
fraction is closest to zeta and mean radius exactly 1 (:func:`bidisperse_radii`).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..version import __version__
from ..case import Case
from ..errors import UserError
from .bidisperse import bidisperse_radii, equivalent_bidisperse
from .distributions import distribution
from .moments import moments
from .sampling import N_PARTICLES

SOURCES = ("analytic", "sample")


def equivalent_case(family: str, alpha: float, n: int, source: str = "analytic",
                    psd: xr.Dataset | None = None, case: str | None = None) -> xr.Dataset:
    """Dataset of the equivalent bidisperse system of ``(family, alpha)`` with ``n`` radii.

    ``psd`` (the sampled case, from :func:`sample_psd`) is required for ``source="sample"``
    and recorded as ``source_case`` when given; ``case`` is the recorded name (default: the
    design name ``eqbi_<family>_a<alpha>[_N<n>]``). Variable ``radius`` [<a>] on dim ``particle``.
    """
    if source not in SOURCES:
        raise UserError(f"equivalent bidisperse source must be one of {', '.join(SOURCES)}, got {source!r}")
    dist = distribution(family, alpha)
    if source == "analytic":
        a_t, s_t = dist.alpha, dist.skewness
    else:
        if psd is None:
            raise UserError("source='sample' needs the sampled size distribution")
        a_t, s_t = float(psd.attrs["alpha"]), float(psd.attrs["skewness"])
    eq = equivalent_bidisperse(a_t, s_t)
    radius, zeta_real = bidisperse_radii(eq["delta"], eq["zeta"], n)
    n_large = int(np.count_nonzero(radius > radius.min()))
    mom = moments(radius)
    attrs = {
        "case": case or Case(f"eqbi_{family}", alpha=dist.alpha).with_n(n, N_PARTICLES).name,
        "family": f"eqbi_{family}",
        "source_case": psd.attrs.get("case", "") if psd is not None else Case(family, alpha=dist.alpha).name,
        "source": source,
        "n_particles": int(n),
        "alpha_target": a_t,
        "skewness_target": s_t,
        "rho_target": eq["rho"],
        "a_l_target": eq["a_l"],
        "a_s_target": eq["a_s"],
        "delta": eq["delta"],
        "zeta_target": eq["zeta"],
        "zeta": zeta_real,
        "n_large": n_large,
        "n_small": int(n) - n_large,
        "rho": n_large / int(n),
        "a_l": float(radius.max()),
        "a_s": float(radius.min()),
        "mean": mom["mean"],
        "alpha": mom["alpha"],
        "skewness": mom["skewness"],
        "polysusp_version": __version__,
    }
    return xr.Dataset(
        {"radius": ("particle", radius, {"units": "<a>", "long_name": "particle radius"})},
        coords={"particle": np.arange(int(n))},
        attrs=attrs,
    )
