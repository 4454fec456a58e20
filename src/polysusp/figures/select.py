"""Pure selections from the aggregated datasets that every figure module shares.

Input: ``rheology.nc`` (dims ``case``, ``phi``, ``seed``; case coordinates ``family``,
``delta``, ``zeta``, ``alpha``, ``n_particles``; variables ``<q>``, ``<q>_err``, ``mask``) as
fixed in ``docs/design.md``. Output: plain numpy arrays and short notes (strings) that say
what a tier lacks, so that a figure is drawn from what exists and says so. Cases are chosen
by the dataset's coordinates (:func:`case_table`), never by reading their names.
No plotting here.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..analysis import select as _analysis_select
from ..case import Case
from ..errors import UserError

#: value selection shared with the claims: one implementation, in polysusp.analysis.select
values = _analysis_select.values
simulated = _analysis_select.simulated
mono_case = _analysis_select.mono_case
curve_of = _analysis_select.curve_of

#: the four rheological quantities, in the order of the paper's panels
QUANTITIES = ("eta_r", "N1", "N2", "Pi")


def require(ds: xr.Dataset, names: tuple[str, ...], what: str) -> None:
    """Raise UserError naming the first variable of ``names`` missing from ``ds``."""
    for name in names:
        if name not in ds.variables:
            raise UserError(f"{what} has no variable {name!r}; regenerate it (docs/design.md)")


def nearest(values: np.ndarray, target: float, tol: float) -> int | None:
    """Index of the entry of ``values`` nearest ``target`` within ``tol``, else None."""
    values = np.asarray(values, dtype=float)
    if values.size == 0:
        return None
    i = int(np.nanargmin(np.abs(values - target))) if np.any(np.isfinite(values)) else None
    if i is None or abs(values[i] - target) > tol:
        return None
    return i


def pick_phi(ds: xr.Dataset, cases: list[str], want: float, notes: list[str], label: str):
    """The phi of ``ds`` to use for ``cases``: ``want`` if any case has it, else the largest
    simulated phi of those cases (with a note). Returns None when none was simulated."""
    phis = np.asarray(ds["phi"].values, dtype=float)
    if not cases:
        return None
    mask = np.asarray(ds["mask"].sel(case=cases).values, dtype=bool).any(axis=0)
    if not mask.any():
        return None
    i = nearest(phis, want, 1e-6)
    if i is not None and mask[i]:
        return float(phis[i])
    chosen = float(phis[mask].max())
    notes.append(f"{label}: no run at phi = {want:g} in this tier; shown at phi = {chosen:g}")
    return chosen


def _particle_numbers(ds: xr.Dataset, cases: np.ndarray) -> np.ndarray:
    """``n_particles`` of each case: the coordinate, else counted from a per-particle
    ``radius`` (NaN-padded, seeds concatenated along ``particle`` with a ``seed`` variable)."""
    if "n_particles" in ds.variables:
        return np.asarray(ds["n_particles"].values, dtype=float)
    if "radius" not in ds.variables or ds["radius"].dims != ("case", "particle"):
        return np.full(cases.size, np.nan)
    r = np.asarray(ds["radius"].values, dtype=float)
    seeds = np.asarray(ds["seed"].values, dtype=float) if "seed" in ds.variables else None
    out = np.empty(cases.size)
    for i in range(cases.size):
        ok = np.isfinite(r[i])
        n_seeds = np.unique(seeds[i][ok]).size if seeds is not None else 1
        out[i] = ok.sum() / max(n_seeds, 1)
    return out


def _repeats(family, delta, zeta, alpha, n) -> np.ndarray:
    """True for a finite-size repeat: a case with the same family and nominal parameters
    (delta, zeta for bidisperse; alpha for the polydisperse and equivalent families) as
    another case of the dataset, with more particles (e.g. normal alpha 0.20 at N = 2000
    beside N = 1000)."""
    def key(i):
        if family[i] == "bidisperse":
            return (family[i], round(float(delta[i]), 9), round(float(zeta[i]), 9))
        if family[i] == "mono":
            return (family[i],)
        return (family[i], round(float(alpha[i]), 9))

    keys = [key(i) for i in range(len(family))]
    smallest: dict = {}
    for k, ni in zip(keys, n):
        if np.isfinite(ni):
            smallest[k] = min(smallest.get(k, np.inf), float(ni))
    return np.array([bool(np.isfinite(ni) and ni > smallest[k]) for k, ni in zip(keys, n)],
                    dtype=bool)


def case_table(ds: xr.Dataset) -> dict[str, np.ndarray]:
    """Case coordinates as numpy arrays: case, family, delta, zeta, alpha, n_particles and
    ``repeat`` (finite-size repeats, which the main figures leave out; :func:`_repeats`).

    From the dataset's coordinates (``rheology.nc`` and ``maron_pierce.nc`` carry them
    all). A coordinate a dataset lacks (``particle_stress.nc`` stores only ``family``) is
    the nominal value of :class:`polysusp.case.Case`, and ``n_particles`` is counted from
    the per-particle radii.
    """
    cases = np.asarray(ds["case"].values).astype(str)
    nominal = None

    def coord(name):
        nonlocal nominal
        if name in ds.variables:
            return np.asarray(ds[name].values, dtype=str if name == "family" else float)
        if nominal is None:
            nominal = [Case.parse(c).coords() for c in cases]
        return np.array([c[name] for c in nominal], dtype=str if name == "family" else float)

    t = {"case": cases, **{k: coord(k) for k in ("family", "delta", "zeta", "alpha")}}
    t["n_particles"] = _particle_numbers(ds, cases)
    t["repeat"] = _repeats(t["family"], t["delta"], t["zeta"], t["alpha"], t["n_particles"])
    return t


def layered_note(ds: xr.Dataset, cases, phis=None) -> str | None:
    """A figure note naming the simulated (case, phi) among ``cases`` (and ``phis``, default
    all) that are layered (:func:`polysusp.analysis.aggregate.layered_points`), or None."""
    from ..analysis.aggregate import layered_points, layered_threshold

    found = layered_points(ds, cases, phis)
    if not found:
        return None
    return (f"layered under shear (layer order S_y > {layered_threshold(ds):g}, 2-3 when "
            "disordered), "
            "eta_r lowered: " + describe_points(found))


def describe_points(points) -> str:
    """'mono at phi = 0.6 (S_y = 9), ...' for (case, phi, S_y) triples."""
    return ", ".join(f"{c} at phi = {p:g} (S_y = {s:.0f})" for c, p, s in points)
