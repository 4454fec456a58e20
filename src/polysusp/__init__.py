"""polysusp: reproduce Pednekar, Chun & Morris (2018, J. Rheol. 62:513) with a fast LF-DEM.

Units throughout: lengths in units of the number-mean radius <a> (a_ref), time in 1/gammadot
(time = strain), stresses in eta_0 gammadot unless a docstring says "simulation units"
(6 pi eta_0 gammadot). Axes: x flow, y velocity gradient, z vorticity.

Python interface (:mod:`polysusp.api`, imported on first use so that ``import polysusp``
stays cheap): ``polysusp.simulate(radii_or_case, phi=..., strain=..., **model)`` -> the run
as an ``xarray.Dataset``; ``polysusp.predict(table_or_radii, phi=...)`` -> the fields of
``polysusp predict --json``; ``polysusp.equivalent(alpha, skewness)`` -> the equivalent
bidisperse system (``.delta``, ``.zeta``). ``polysusp.predict`` is also the subpackage
:mod:`polysusp.predict`, made callable.
"""

from .version import __version__

__all__ = ["__version__", "equivalent", "predict", "simulate"]


def __getattr__(name):
    """Lazy access to the Python interface (PEP 562)."""
    if name in ("simulate", "equivalent"):
        from . import api

        return getattr(api, name)
    if name == "predict":
        # the subpackage polysusp.predict, callable as polysusp.api.predict: importing any of
        # its modules binds the attribute to the subpackage, so that is what it always is
        import importlib

        return importlib.import_module(f"{__name__}.predict")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
