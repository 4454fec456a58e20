"""Values of the rheology dataset selected by case coordinates (lowest analysis layer).

Input: ``rheology.nc`` (dims ``case``, ``phi``; case coordinates ``family``, ``delta``,
``zeta``, ``alpha``, ``n_particles``; variables ``<q>``, ``<q>_err``, ``mask``; docs/design.md).
Cases are found through these coordinates, never by reading their names. A case is
identified by its family and its nominal coordinates: (delta, zeta) for ``bidisperse``,
alpha for ``normal``, ``lognormal`` and their ``eqbi_*`` equivalents, nothing for ``mono``.
Cases sharing an identity but not ``n_particles`` are finite-size repeats: the one with the
fewest particles is the base (the tier's default N), the others are repeats. A suspension's
Maron-Pierce curve is that of its fitted case with the most particles (:func:`curve_of`).
Used by :mod:`polysusp.analysis.claims` and the figures (:mod:`polysusp.figures.select`).
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from ..errors import UserError

#: the case coordinates every dataset by case carries (rheology.nc, maron_pierce.nc)
CASE_COORDS = ("family", "delta", "zeta", "alpha", "skewness", "n_particles")

#: coordinates that identify a case within its family (finite-size repeats share them)
IDENTITY = {"mono": (), "bidisperse": ("delta", "zeta")}
_ATOL = 1e-6


def case_coordinates(ds: xr.Dataset) -> dict:
    """The :data:`CASE_COORDS` that ``ds`` has, to carry over to a dataset derived from it."""
    return {k: ds[k] for k in CASE_COORDS if k in ds.coords}


def _identity_coords(family: str) -> tuple[str, ...]:
    return IDENTITY.get(family, ("alpha",))


def _column(ds: xr.Dataset, key: str) -> np.ndarray:
    """Values of the case coordinate ``key``, or a UserError naming it."""
    if key not in ds.variables:
        raise UserError(f"rheology dataset has no case coordinate {key!r}; rebuild it with "
                        "polysusp aggregate (docs/design.md)")
    return np.asarray(ds[key].values)


def simulated(ds: xr.Dataset, case: str, phi: float | None = None) -> np.ndarray | bool:
    """``mask`` of one case (over phi, or at one phi): True where it was simulated."""
    m = ds["mask"].sel(case=case)
    if phi is not None:
        m = m.sel(phi=phi)
    return np.asarray(m.values, dtype=bool)


def values(ds: xr.Dataset, case: str, quantity: str, phi=None) -> tuple:
    """(value, standard error) of ``quantity`` for one case, over phi or at one phi; NaN
    where the case was not simulated (mask False)."""
    sel = {"case": case} if phi is None else {"case": case, "phi": phi}
    v = np.asarray(ds[quantity].sel(**sel).values, dtype=float)
    e = np.asarray(ds[f"{quantity}_err"].sel(**sel).values, dtype=float)
    m = simulated(ds, case, phi)
    return np.where(m, v, np.nan), np.where(m, e, np.nan)


def _grid_phi(ds: xr.Dataset, case: str | None, phi: float) -> float | None:
    """The dataset's phi within 1e-6 of ``phi`` if ``case`` is in it, else None."""
    if case is None or case not in ds["case"].values:
        return None
    phis = np.asarray(ds["phi"].values, dtype=float)
    j = np.flatnonzero(np.isclose(phis, phi, rtol=0, atol=_ATOL))
    return float(phis[j[0]]) if j.size else None


def point(ds: xr.Dataset, case: str | None, phi: float, quantity: str = "eta_r"
          ) -> tuple[float, float]:
    """(value, standard error) of one case at one phi; (nan, nan) if the case is None or
    absent, or phi is not on the grid (within 1e-6), or the point was not simulated."""
    p = _grid_phi(ds, case, phi)
    if p is None:
        return math.nan, math.nan
    v, e = values(ds, case, quantity, p)
    return float(v), float(e)


def point_dof(ds: xr.Dataset, case: str | None, phi: float, quantity: str = "eta_r") -> float:
    """Degrees of freedom of the error of one point (``<quantity>_dof``; :mod:`polysusp.stats`):
    0 where the error may not decide a verdict or the point is absent; inf for a dataset or
    a part (``_hyd``, ``_con``) without them."""
    base = quantity.removesuffix("_hyd").removesuffix("_con")
    if f"{base}_dof" not in ds.variables:
        return math.inf
    p = _grid_phi(ds, case, phi)
    if p is None or not simulated(ds, case, p):
        return 0.0
    return float(ds[f"{base}_dof"].sel(case=case, phi=p).values)


def n_layered(ds: xr.Dataset, case: str | None, phi: float) -> int:
    """Runs of one point left out of its mean for layering (``n_layered``); 0 for an absent
    point or a dataset without the variable."""
    if "n_layered" not in ds.variables:
        return 0
    p = _grid_phi(ds, case, phi)
    if p is None or not simulated(ds, case, p):
        return 0
    return int(ds["n_layered"].sel(case=case, phi=p).values)


def cases(ds: xr.Dataset, family: str, repeats: bool = False, **coords) -> list[str]:
    """Cases of ``family`` whose coordinates equal ``coords`` (e.g. ``delta=2``, ``alpha=0.2``,
    ``n_particles=100``; within 1e-6), in dataset order. Finite-size repeats are left out
    unless ``repeats`` (or ``n_particles`` is given)."""
    names = np.asarray(ds["case"].values).astype(str)
    keep = _column(ds, "family").astype(str) == family
    for key, want in coords.items():
        have = _column(ds, key).astype(float)
        keep &= np.isclose(have, float(want), rtol=0, atol=_ATOL)
    found = [str(c) for c in names[keep]]
    if repeats or "n_particles" in coords:
        return found
    return [c for c in found if base_of(ds, c) == c]


def one_case(ds: xr.Dataset, family: str, **coords) -> str | None:
    """The base case (fewest particles) of ``family`` with ``coords``, or None."""
    found = cases(ds, family, **coords)
    return found[0] if found else None


def mono_case(ds: xr.Dataset) -> str | None:
    """The monodisperse base case (fewest particles; ``mono`` or e.g. ``mono_N400`` when a
    tier runs it at another N), or None; by name for datasets without case coordinates."""
    if "family" not in ds.variables:
        names = [str(c) for c in np.asarray(ds["case"].values)]
        return "mono" if "mono" in names else None
    return one_case(ds, "mono")


def _coord(ds: xr.Dataset, case: str, key: str) -> float:
    _column(ds, key)
    return float(ds[key].sel(case=case).values)


def identity(ds: xr.Dataset, case: str) -> dict[str, float]:
    """The nominal coordinates identifying ``case`` in its family (see module docstring)."""
    fam = str(ds["family"].sel(case=case).values)
    return {k: _coord(ds, case, k) for k in _identity_coords(fam)}


def _same_identity(ds: xr.Dataset, case: str) -> list[str]:
    fam = str(ds["family"].sel(case=case).values)
    return cases(ds, fam, repeats=True, **identity(ds, case))


def base_of(ds: xr.Dataset, case: str) -> str:
    """The case with the fewest particles among those sharing ``case``'s identity."""
    group = _same_identity(ds, case)
    return min(group, key=lambda c: (_coord(ds, c, "n_particles"), group.index(c)))


def repeats(ds: xr.Dataset) -> list[tuple[str, str]]:
    """(repeat, base) pairs: every case with more particles than the base of its identity."""
    out = []
    for c in np.asarray(ds["case"].values).astype(str):
        b = base_of(ds, str(c))
        if b != c:
            out.append((str(c), b))
    return out


def curve_of(fits: xr.Dataset, case: str) -> str:
    """The case whose Maron-Pierce curve stands for ``case``'s identity: among it and its
    finite-size repeats with a fitted ``phi_m``, the one with the most particles (the box
    nearest the paper's; a tier may run a wide mixture's whole curve at a larger N beside a
    point of the same system at its default N); ``case`` itself if none is fitted.
    ``fits``: ``phi_m`` by case with the case coordinates (``maron_pierce.nc``; without
    them, or without ``case``, ``case``)."""
    if "family" not in fits.variables or case not in fits["case"].values:
        return case
    group = [c for c in _same_identity(fits, case)
             if np.isfinite(float(fits["phi_m"].sel(case=c).values))]
    if not group:
        return case
    return max(group, key=lambda c: _coord(fits, c, "n_particles"))  # the first on a tie


def fitted_curves(fits: xr.Dataset, family: str, **coords) -> list[str]:
    """:func:`curve_of` of every base case of ``family`` with ``coords`` whose identity has
    a fitted ``phi_m``, in dataset order: one curve per suspension."""
    out = [curve_of(fits, c) for c in cases(fits, family, **coords)]
    return [c for c in out if np.isfinite(float(fits["phi_m"].sel(case=c).values))]


def zeta_curve(ds: xr.Dataset, delta: float, phi: float, quantity: str = "eta_r",
               with_mono: bool = True) -> dict:
    """``quantity`` against zeta for the bidisperse cases of one delta at one phi.

    One point per zeta: finite-size repeats are left out (they would put two points at one
    zeta). Only simulated points, sorted by zeta (stable); the monodisperse base case closes
    the curve at zeta = 0 and 1 (size invariance: all-small and all-large are the same
    suspension) if simulated. Returns arrays ``zeta``, ``value``, ``err``, ``dof``, ``case``.
    """
    zs, vs, es, ds_, cs = [], [], [], [], []
    for case in cases(ds, "bidisperse", delta=delta):
        v, e = point(ds, case, phi, quantity)
        if np.isfinite(v):
            zs.append(_coord(ds, case, "zeta")), vs.append(v), es.append(e), cs.append(case)
            ds_.append(point_dof(ds, case, phi, quantity))
    mono = one_case(ds, "mono") if with_mono else None
    v, e = point(ds, mono, phi, quantity)
    if np.isfinite(v):
        for z in (0.0, 1.0):
            zs.append(z), vs.append(v), es.append(e), cs.append(mono)
            ds_.append(point_dof(ds, mono, phi, quantity))
    order = np.argsort(zs, kind="stable")
    return {
        "zeta": np.asarray(zs, dtype=float)[order],
        "value": np.asarray(vs, dtype=float)[order],
        "err": np.asarray(es, dtype=float)[order],
        "dof": np.asarray(ds_, dtype=float)[order],
        "case": np.asarray(cs, dtype=str)[order],
    }
