"""The phi_m(delta, zeta) map: Maron-Pierce jamming fractions of the campaign's bidisperse
cases, interpolated over the (size ratio, large-particle volume fraction) plane.

Nodes (:func:`map_nodes`): every bidisperse case ``bi_d<delta>_z<zeta>`` whose Maron-Pierce
fit (:mod:`polysusp.analysis.fitting`) succeeded, plus the monodisperse fit placed on the
edges of the plane where a bidisperse system is monodisperse: delta = 1 (at zeta 0, 1 and
every node's zeta) and zeta = 0 or 1 (at every node's delta).

Interpolation (:class:`PhiMMap`): piecewise linear on the Delaunay triangulation of the
nodes in (ln delta, zeta). It is exact at the nodes, bounded by the three vertex values in
every triangle, and undefined outside the nodes' convex hull (a UserError there). Its
uncertainty has two parts, added in quadrature:

* fit: the vertices' standard errors propagated through the barycentric weights lambda_i,
  with the weights of nodes from the same case (the monodisperse edge nodes) summed first
  (they are one number): sigma_fit^2 = sum_cases (sum_{i in case} lambda_i)^2 sigma_case^2;
* interpolation: ``loo_rms``, the RMS leave-one-out residual of the bidisperse nodes (each
  node predicted from the map without it), scaled by 1.5 (1 - max lambda_i): zero at a node,
  loo_rms at a triangle's centroid.

The map file (:func:`build_map`) also carries the amplitudes of the pooled scaling forms of
the normal-stress difference and the particle pressure used by ``polysusp predict``:
N2 = -A_N2 (1 - phi/phi_m)^-2 and Pi = A_Pi (1 - phi/phi_m)^-2 [eta_0 gammadot], with each
case's own eta_r phi_m, A fitted by weighted least squares over the map's cases.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from ..case import Case
from ..errors import UserError
from . import select

#: observables of the pooled scaling forms and their signs (N2 < 0, Pi > 0)
SCALING_FORMS = {"N2": -1.0, "Pi": 1.0}
#: factor turning the leave-one-out RMS into the interpolation error at a triangle's centroid
CENTROID_FACTOR = 1.5


def map_nodes(fits: xr.Dataset) -> dict:
    """Nodes of the map from a Maron-Pierce fit dataset (``results/fits/maron_pierce.nc``).

    Returns arrays ``delta``, ``zeta``, ``phi_m``, ``phi_m_err`` and ``case`` (source case of
    each node; ``mono`` for the edge nodes). UserError without a monodisperse fit.
    """
    cases = [str(c) for c in fits["case"].values]
    pm = np.asarray(fits["phi_m"].values, float)
    pe = np.asarray(fits["phi_m_err"].values, float)
    ok = np.isfinite(pm) & np.isfinite(pe)
    mono = select.mono_case(fits)
    if mono is None or not ok[cases.index(mono)]:
        raise UserError("the phi_m map needs the Maron-Pierce fit of the monodisperse case "
                        "(mono at 3 or more phi); run the campaign's mono group")
    i0 = cases.index(mono)
    bi = []
    by_coords = "family" in fits.variables  # one curve per system by its coordinates (select)
    curves = set(select.fitted_curves(fits, "bidisperse")) if by_coords else set()
    for i, c in enumerate(cases):
        if by_coords:
            if not ok[i] or c not in curves:
                continue
            bi.append((float(fits["delta"].sel(case=c)), float(fits["zeta"].sel(case=c)),
                       pm[i], pe[i], c))
            continue
        try:
            info = Case.parse(c)
        except UserError:
            continue
        if info.family == "bidisperse" and ok[i] and info.n is None:
            bi.append((info.delta, info.zeta, pm[i], pe[i], c))
    deltas = sorted({b[0] for b in bi})
    zetas = sorted({0.0, 1.0} | {b[1] for b in bi})
    edge = [(1.0, z) for z in zetas] + [(d, z) for d in deltas for z in (0.0, 1.0)]
    rows = bi + [(d, z, pm[i0], pe[i0], "mono") for d, z in edge]
    d, z, p, e, c = zip(*rows)
    return {"delta": np.array(d, float), "zeta": np.array(z, float), "phi_m": np.array(p, float),
            "phi_m_err": np.array(e, float), "case": np.array(c, dtype=str)}


def _coords(delta, zeta):
    return np.column_stack([np.log(np.asarray(delta, float)), np.asarray(zeta, float)])


@dataclass
class PhiMMap:
    """Piecewise-linear phi_m(delta, zeta) over the nodes (module docstring)."""

    delta: np.ndarray
    zeta: np.ndarray
    phi_m: np.ndarray
    phi_m_err: np.ndarray
    case: np.ndarray
    loo_rms: float = 0.0

    def __post_init__(self):
        from scipy.spatial import Delaunay, QhullError

        if len(self.delta) < 3:
            raise UserError("the phi_m map needs at least 3 nodes")
        try:
            self._tri = Delaunay(_coords(self.delta, self.zeta))
        except QhullError:
            raise UserError("the phi_m map's nodes are all on one line; it needs bidisperse "
                            "fits at delta > 1") from None

    @property
    def delta_range(self) -> tuple[float, float]:
        return float(self.delta.min()), float(self.delta.max())

    def weights(self, delta: float, zeta: float) -> tuple[np.ndarray, np.ndarray] | None:
        """(vertex indices, barycentric weights) of the triangle holding the point, or None."""
        x = _coords([delta], [zeta])
        k = int(self._tri.find_simplex(x, tol=1e-12)[0])
        if k < 0:
            return None
        t = self._tri.transform[k]
        b = t[:2] @ (x[0] - t[2])
        lam = np.append(b, 1.0 - b.sum())
        lam = np.clip(lam, 0.0, 1.0)
        return self._tri.simplices[k], lam / lam.sum()

    def grid(self, deltas, zetas) -> np.ndarray:
        """phi_m on the grid deltas x zetas (NaN outside the hull), vectorised."""
        D, Z = np.meshgrid(np.asarray(deltas, float), np.asarray(zetas, float), indexing="ij")
        x = _coords(D.ravel(), Z.ravel())
        k = self._tri.find_simplex(x, tol=1e-12)
        out = np.full(x.shape[0], np.nan)
        inside = k >= 0
        t = self._tri.transform[k[inside]]
        b = np.einsum("nij,nj->ni", t[:, :2], x[inside] - t[:, 2])
        lam = np.column_stack([b, 1.0 - b.sum(axis=1)])
        out[inside] = np.sum(lam * self.phi_m[self._tri.simplices[k[inside]]], axis=1)
        return out.reshape(D.shape)

    def evaluate(self, delta: float, zeta: float) -> dict:
        """phi_m, its error and the parts (``fit_err``, ``interp_err``) at (delta, zeta).

        UserError outside the nodes' hull (the map covers delta in ``delta_range``).
        """
        w = self.weights(delta, zeta)
        if w is None:
            lo, hi = self.delta_range
            raise UserError(
                f"the equivalent bidisperse system (delta={delta:.3g}, zeta={zeta:.3g}) lies outside "
                f"the phi_m map (delta {lo:g}-{hi:g} where fitted); add bidisperse cases there or "
                "use --no-map for the Desmond-Weeks estimates alone")
        idx, lam = w
        val = float(np.dot(lam, self.phi_m[idx]))
        per_case: dict[str, float] = {}
        for i, l_ in zip(idx, lam):
            per_case[self.case[i]] = per_case.get(self.case[i], 0.0) + l_
        err_of = {self.case[i]: self.phi_m_err[i] for i in idx}
        fit = math.sqrt(sum((s * err_of[c]) ** 2 for c, s in per_case.items()))
        interp = CENTROID_FACTOR * (1.0 - float(lam.max())) * self.loo_rms
        return {"phi_m": val, "phi_m_err": math.hypot(fit, interp), "fit_err": fit,
                "interp_err": interp, "nodes": [str(self.case[i]) for i in idx]}

    @classmethod
    def from_nodes(cls, nodes: dict, loo: bool = True) -> PhiMMap:
        m = cls(nodes["delta"], nodes["zeta"], nodes["phi_m"], nodes["phi_m_err"], nodes["case"])
        if loo:
            m.loo_rms = leave_one_out_rms(nodes)
        return m

    @classmethod
    def from_dataset(cls, ds: xr.Dataset) -> PhiMMap:
        need = ("delta", "zeta", "phi_m", "phi_m_err", "source_case")
        missing = [k for k in need if k not in ds.variables]
        if missing:
            raise UserError(f"the phi_m map file lacks {', '.join(missing)}; rebuild it with "
                            "`snakemake -j2 phi_m_map`")
        return cls(ds["delta"].values, ds["zeta"].values, ds["phi_m"].values,
                   ds["phi_m_err"].values, ds["source_case"].values.astype(str),
                   float(ds.attrs.get("loo_rms", 0.0)))


def leave_one_out_rms(nodes: dict) -> float:
    """RMS of phi_m(node) - map-without-that-node(node) over the bidisperse nodes that stay
    inside the reduced map; 0 when there is no such node."""
    res = []
    bi = np.flatnonzero(nodes["case"] != "mono")
    for i in bi:
        keep = np.arange(len(nodes["delta"])) != i
        sub = {k: v[keep] for k, v in nodes.items()}
        # the edge nodes at the removed node's delta stay (they come from mono)
        try:
            m = PhiMMap.from_nodes(sub, loo=False)
            w = m.weights(nodes["delta"][i], nodes["zeta"][i])
        except UserError:
            continue
        if w is not None:
            res.append(float(np.dot(w[1], m.phi_m[w[0]])) - nodes["phi_m"][i])
    return float(np.sqrt(np.mean(np.square(res)))) if res else 0.0


def pooled_amplitude(rheo: xr.Dataset, fits: xr.Dataset, name: str, cases) -> dict:
    """Amplitude A of |X| = A (1 - phi/phi_m)^-2 over ``cases`` with each case's eta_r phi_m.

    Weighted least squares, linear in A: A = sum(y f / s^2) / sum(f^2 / s^2). Returns ``amp``,
    ``amp_err`` (from the stated errors), ``chi2_red`` and ``n_points``.
    """
    ys, fs, ss = [], [], []
    fit_cases = [str(c) for c in fits["case"].values]
    for c in cases:
        if c not in fit_cases or c not in rheo["case"].values:
            continue
        pm = float(fits["phi_m"].values[fit_cases.index(c)])
        if not np.isfinite(pm):
            continue
        sel = rheo.sel(case=c)
        m = np.asarray(sel["mask"].values, bool)
        phi = rheo["phi"].values[m]
        y = np.abs(np.asarray(sel[name].values, float)[m])
        s = np.asarray(sel[name + "_err"].values, float)[m]
        ok = np.isfinite(y) & (phi < pm)
        ys += list(y[ok])
        fs += list((1.0 - phi[ok] / pm) ** -2)
        ss += list(s[ok])
    y, f, s = (np.array(v, float) for v in (ys, fs, ss))
    if y.size == 0:
        return {"amp": math.nan, "amp_err": math.nan, "chi2_red": math.nan, "n_points": 0}
    weighted = bool(np.all(np.isfinite(s) & (s > 0)))
    w = 1.0 / s**2 if weighted else np.ones_like(y)
    amp = float(np.sum(w * y * f) / np.sum(w * f * f))
    r = y - amp * f
    dof = max(y.size - 1, 1)
    if weighted:
        err = float(1.0 / math.sqrt(np.sum(w * f * f)))
        chi2 = float(np.sum(w * r * r) / dof) if y.size > 1 else math.nan
    else:
        err = float(math.sqrt(np.sum(r * r) / dof / np.sum(f * f))) if y.size > 1 else math.nan
        chi2 = math.nan
    return {"amp": amp, "amp_err": err, "chi2_red": chi2, "n_points": int(y.size)}


def build_map(fits: xr.Dataset, rheo: xr.Dataset | None = None, n_delta: int = 61,
              n_zeta: int = 51) -> xr.Dataset:
    """The map dataset: nodes (dim ``node``), the interpolated grid (``phi_m_grid`` on
    ``delta_grid`` x ``zeta_grid``, NaN outside the hull) and the pooled amplitudes."""
    nodes = map_nodes(fits)
    m = PhiMMap.from_nodes(nodes)
    dg = np.exp(np.linspace(0.0, math.log(nodes["delta"].max()), n_delta))
    zg = np.linspace(0.0, 1.0, n_zeta)
    grid = m.grid(dg, zg)
    n = len(nodes["delta"])
    ds = xr.Dataset(
        {
            "delta": ("node", nodes["delta"], {"units": "1", "long_name": "size ratio a_l/a_s"}),
            "zeta": ("node", nodes["zeta"], {"units": "1",
                                             "long_name": "volume fraction of large particles"}),
            "phi_m": ("node", nodes["phi_m"], {"units": "1", "long_name": "Maron-Pierce phi_m"}),
            "phi_m_err": ("node", nodes["phi_m_err"], {"units": "1",
                                                       "long_name": "standard error of phi_m"}),
            "source_case": ("node", nodes["case"], {"long_name": "case whose fit gives the node"}),
            "phi_m_grid": (("delta_grid", "zeta_grid"), grid,
                           {"units": "1", "long_name": "interpolated phi_m (NaN outside the map)"}),
        },
        coords={"node": np.arange(n), "delta_grid": dg, "zeta_grid": zg},
    )
    ds.attrs = {
        "method": "piecewise-linear interpolation on the Delaunay triangulation of the nodes in "
                  "(ln delta, zeta); mono on the edges delta=1, zeta=0, zeta=1",
        "loo_rms": m.loo_rms,
        "n_bidisperse_nodes": int(np.sum(nodes["case"] != "mono")),
        "delta_max": float(nodes["delta"].max()),
        "phi_m_mono": float(nodes["phi_m"][nodes["case"] == "mono"][0]),
        "phi_m_mono_err": float(nodes["phi_m_err"][nodes["case"] == "mono"][0]),
        "tier": str(fits.attrs.get("tier", "unknown")),
    }
    if rheo is not None:
        map_cases = sorted(set(nodes["case"].tolist()))
        for name, sign in SCALING_FORMS.items():
            if name in rheo and name + "_err" in rheo:
                a = pooled_amplitude(rheo, fits, name, map_cases)
                ds.attrs.update({f"amp_{name}": a["amp"], f"amp_{name}_err": a["amp_err"],
                                 f"chi2_red_{name}": a["chi2_red"],
                                 f"n_points_{name}": a["n_points"], f"sign_{name}": sign})
    return ds


def write_map(ds: xr.Dataset, path) -> None:
    """Write the map dataset (netCDF4), creating the directory."""
    from ..files import write_netcdf

    write_netcdf(ds, path)


def read_map(path) -> xr.Dataset:
    """Load a map file; UserError naming how to build it if it is missing."""
    from pathlib import Path

    if not Path(path).exists():
        raise UserError(f"no phi_m map at {path}; build it with `snakemake -j2 phi_m_map`")
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return ds.load()
