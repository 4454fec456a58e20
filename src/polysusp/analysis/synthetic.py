"""Seeded synthetic run files and datasets with known answers (for tests, docs and rule checks).

One phi_m law (:func:`synthetic_phi_m`) and one radius generator (:func:`synthetic_radii`)
serve both levels: run files that go through the real aggregation, and the datasets of
docs/design.md ("Datasets") built directly for the figure and paper code. Every dataset says
``provenance = "synthetic"``; none is a result.

:func:`run_dataset` builds (and :func:`write_synthetic_run` writes) a file with the layout of a ``polysusp simulate`` run file
(docs/design.md, "Run file"): time series on ``time`` (coordinate ``strain``), per-particle
time-averaged stresslets, pair histograms, snapshots and attributes. The numbers are *not*
physics; they are made from known formulas so that the analysis can be checked:

* mean rheology follows Maron-Pierce with a per-case ``phi_m`` (:func:`synthetic_phi_m`):
  eta_r = (1 - phi/phi_m)^-2, N1 = 0.05 eta_r, N2 = -0.25 eta_r, Pi = 0.6 eta_r; hydrodynamic part
  ``1 + 0.4 (eta_r - 1)`` (for eta_r; 0.4 x for the others), contact part the rest;
* fluctuations are AR(1) with relative amplitude ``noise`` and correlation strain ``tau``,
  multiplied in after a start-up ramp that decays over the first ``transient`` strain;
* particle stresslets: ``stress_hyd_xy = 2 a^3 eta_r``, ``stress_con_xy = 3 a^3 eta_r``;
* pair histograms are Poisson counts of an ideal hard-core g (0 inside contact, 1 outside),
  cells in small radii, normalised as :mod:`polysusp.sim.pairhist` does.

Lengths in mean radii, stresses in eta0 gammadot, time in strain.
"""

from __future__ import annotations

import math
import zlib
from pathlib import Path

import numpy as np
import xarray as xr
from scipy.signal import lfilter

from ..case import Case
from ..psd.moments import solid_volume
from ..sim.params import ModelParams
from . import select
from .aggregate import LAYERED, LAYERED_ATTR, case_coords, run_parameters

#: model parameters a synthetic run file records, as ``polysusp simulate`` writes them
MODEL_ATTRS = ModelParams().as_attrs()

OBSERVABLES = ("eta_r", "N1", "N2", "Pi")
COMPONENTS = ("xx", "xy", "xz", "yy", "yz", "zz")
PAIRS = ("ss", "ls", "ll")
#: mean of each observable relative to the Maron-Pierce eta_r (synthetic law, not physics)
AMPLITUDE = {"eta_r": 1.0, "N1": 0.05, "N2": -0.25, "Pi": 0.6}


def synthetic_phi_m(case: str) -> float:
    """Known jamming fraction of a synthetic case (smooth in delta, zeta, alpha)."""
    c = Case.parse(case)
    fam = c.family
    if fam == "mono":
        return 0.62
    if fam == "bidisperse":
        d, z = c.delta, c.zeta
        bump = (z**1.3 * (1.0 - z) ** 0.7) / (0.65**1.3 * 0.35**0.7)  # max 1 at zeta = 0.65
        return 0.62 + 0.08 * (1.0 - 1.0 / d) * bump
    slope = 0.2 if fam.endswith("normal") and "lognormal" not in fam else 0.25
    return 0.62 + slope * c.alpha


def synthetic_truth(case: str, phi: float) -> dict[str, float]:
    """Exact steady means of a synthetic run: observables and their hyd/con parts."""
    eta = (1.0 - phi / synthetic_phi_m(case)) ** -2
    out = {}
    for name, amp in AMPLITUDE.items():
        total = amp * eta
        if name == "eta_r":
            hyd = 1.0 + 0.4 * (eta - 1.0)
        else:
            hyd = 0.4 * total
        out[name] = total
        out[name + "_hyd"] = hyd
        out[name + "_con"] = total - hyd
    out["contact_number"] = 6.0 * phi / synthetic_phi_m(case)
    out["max_overlap"] = 0.01
    return out


def synthetic_radii(case: str, n: int, seed: int = 0) -> np.ndarray:
    """Radii (mean 1) for a synthetic case: ones, two sizes, or a clipped normal/log-normal."""
    c = Case.parse(case)
    fam = c.family
    rng = np.random.default_rng(seed)
    if fam == "mono":
        return np.ones(n)
    if fam in ("bidisperse", "eqbi_normal", "eqbi_lognormal"):
        if fam == "bidisperse":
            d, z = c.delta, c.zeta
            rho = z / (d**3 * (1.0 - z) + z)  # number fraction of large spheres
        else:
            a = c.alpha
            if fam == "eqbi_normal":
                s = 0.0
            else:
                w = math.log(1.0 + a * a)
                s = (math.exp(w) + 2.0) * math.sqrt(math.exp(w) - 1.0)
            # two-point distribution: skewness (1 - 2 rho) / sqrt(rho (1 - rho)) = s
            rho = 0.5 * (1.0 - s / math.sqrt(s * s + 4.0))
            d = (1.0 + a * math.sqrt((1 - rho) / rho)) / (1.0 - a * math.sqrt(rho / (1 - rho)))
        n_l = max(1, min(n - 1, round(rho * n)))
        a_s = n / (n_l * d + (n - n_l))
        r = np.full(n, a_s)
        r[:n_l] = d * a_s
        return r
    a = c.alpha
    if fam == "normal":
        r = rng.normal(1.0, a, size=n)
    else:
        w = math.log(1.0 + a * a)
        r = rng.lognormal(-0.5 * w, math.sqrt(w), size=n)
    r = np.clip(r, 0.4, 1.6)
    return r / r.mean()


def _ar1(rng: np.random.Generator, n: int, rho: float) -> np.ndarray:
    """Unit-variance stationary AR(1) series of length n with lag-1 correlation rho."""
    e = rng.standard_normal(n) * math.sqrt(1.0 - rho * rho)
    e[0] = rng.standard_normal()
    return lfilter([1.0], [1.0, -rho], e)


def _ideal_pair_counts(radii, phi, n_samples, hx, slab_half):
    """Expected pair-histogram counts and per-cell norms for a hard-core ideal g.

    Same convention as :class:`polysusp.sim.pairhist.PairHistogram`: cells in small radii,
    ``norm`` = N_ref * partner density * cell area * slab thickness summed over samples.
    """
    a_s, a_l = radii.min(), radii.max()
    volume = solid_volume(radii) / phi / a_s**3  # in small radii^3
    small = radii < 0.5 * (a_s + a_l) if a_l > a_s * (1 + 1e-9) else np.ones(radii.size, bool)
    n_s, n_l = int(small.sum()), int((~small).sum())
    delta = a_l / a_s
    spec = {"ss": (n_s, n_s - 1, 2.0), "ls": (n_l, n_s, 1.0 + delta), "ll": (n_l, n_l - 1, 2 * delta)}
    w = hx[1] - hx[0]
    X, Y = np.meshgrid(hx, hx, indexing="ij")
    r = np.hypot(X, Y)
    hist = np.zeros((3, hx.size, hx.size))
    norm = np.zeros(3)
    for k, p in enumerate(PAIRS):
        n_ref, n_partner, contact = spec[p]
        norm[k] = n_samples * n_ref * max(n_partner, 0) / volume * w * w * 2.0 * slab_half
        hist[k] = norm[k] * (r >= contact)
    return hist, norm


def run_dataset(
    case: str,
    phi: float,
    seed: int,
    n_particles: int = 60,
    strain: float = 10.0,
    transient: float = 1.0,
    sample_interval: float = 0.01,
    noise: float = 0.1,
    tau: float = 0.05,
    radii: np.ndarray | None = None,
    n_snapshots: int = 2,
) -> xr.Dataset:
    """A synthetic run file (in memory); its exact steady means are :func:`synthetic_truth`.

    ``noise`` is the relative standard deviation of every series, ``tau`` its correlation
    strain (AR(1) with lag-1 correlation exp(-sample_interval/tau)). Reproducible for a seed.
    """
    rng = np.random.default_rng([seed, zlib.crc32(case.encode()), round(phi * 100)])
    if radii is None:
        radii = synthetic_radii(case, n_particles, seed=0)
    radii = np.asarray(radii, float)
    n = radii.size
    truth = synthetic_truth(case, phi)
    s = np.arange(0, round(strain / sample_interval) + 1) * sample_interval
    ramp = 1.0 - 0.8 * np.exp(-s / max(transient / 10.0, 1e-6))
    rho = math.exp(-sample_interval / tau)
    data: dict[str, tuple] = {}
    for name in OBSERVABLES:
        fluct = 1.0 + noise * _ar1(rng, s.size, rho)
        for part in ("", "_hyd", "_con"):
            key = name + part
            data[key] = (("time",), truth[key] * ramp * fluct, {"units": "eta0 gammadot"
                         if name != "eta_r" else "1", "long_name": f"synthetic {key}"})
    data["contact_number"] = (("time",), truth["contact_number"] * ramp, {"units": "1",
                              "long_name": "mean contacts per particle"})
    data["max_overlap"] = (("time",), np.full(s.size, truth["max_overlap"]),
                           {"units": "1", "long_name": "largest overlap / mean radius"})
    data["mean_overlap"] = (("time",), np.full(s.size, 0.2 * truth["max_overlap"]),
                            {"units": "1", "long_name": "mean overlap / mean radius"})
    data["dt"] = (("time",), np.full(s.size, 1e-3), {"units": "strain", "long_name": "time step"})
    data["radius"] = (("particle",), radii, {"units": "mean radius", "long_name": "radius"})
    sh = np.zeros((n, 6))
    sc = np.zeros((n, 6))
    sh[:, 1] = 2.0 * radii**3 * truth["eta_r"]
    sc[:, 1] = 3.0 * radii**3 * truth["eta_r"]
    data["stress_hyd"] = (("particle", "component"), sh, {"units": "eta0 gammadot a^3",
                          "long_name": "time-averaged 6 pi S^H"})
    data["stress_con"] = (("particle", "component"), sc, {"units": "eta0 gammadot a^3",
                          "long_name": "time-averaged 6 pi S^C"})
    n_hist_samples = int(np.sum(s >= transient))
    width = 0.25
    hx = hy = -10.0 + (np.arange(80) + 0.5) * width
    hist, norm = _ideal_pair_counts(radii, phi, n_hist_samples, hx, 1.0)
    data["pair_hist"] = (("pair", "hx", "hy"), rng.poisson(hist).astype(np.int64),
                         {"units": "1", "long_name": "pair counts (slab |dz| < a_unit)",
                          "bin_width": width, "r_max": 10.0, "a_unit": float(radii.min()),
                          "slab_half_thickness": 1.0})
    data["pair_norm"] = (("pair",), norm, {"units": "1",
                         "long_name": "ideal-gas count per cell summed over samples"})
    box = (solid_volume(radii) / phi) ** (1.0 / 3.0)
    data["snapshot_x"] = (("snapshot", "particle", "xyz"), rng.uniform(0, box, (n_snapshots, n, 3)),
                          {"units": "mean radius", "long_name": "positions"})
    data["snapshot_strain"] = (("snapshot",), np.linspace(transient, strain, n_snapshots),
                               {"units": "strain", "long_name": "snapshot strain"})
    ds = xr.Dataset(
        {k: xr.Variable(*v) for k, v in data.items()},
        coords={"strain": ("time", s, {"units": "strain", "long_name": "accumulated strain"}),
                "component": list(COMPONENTS), "pair": list(PAIRS),
                "hx": ("hx", hx, {"units": "a_unit", "long_name": "flow separation"}),
                "hy": ("hy", hy, {"units": "a_unit", "long_name": "gradient separation"})},
        attrs={"case": case, "phi": float(phi), "seed": int(seed), "n_particles": int(n),
               "run_strain": float(strain), "transient": float(transient),
               "sample_interval": float(sample_interval), "box": [box, box, box],
               "polysusp_version": "synthetic", "git_commit": "none",
               "synthetic": 1, "synthetic_phi_m": synthetic_phi_m(case), **MODEL_ATTRS},
    )
    return ds


def write_synthetic_run(path: str | Path, case: str, phi: float, seed: int,
                        **kwargs) -> dict[str, float]:
    """Write :func:`run_dataset` to ``path`` (netCDF) and return its exact steady means
    (:func:`synthetic_truth`); keyword arguments go to :func:`run_dataset`."""
    ds = run_dataset(case, phi, seed, **kwargs)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(path, engine="netcdf4")
    return synthetic_truth(case, phi)


def write_synthetic_campaign(config: dict, root: str | Path = ".", max_particles: int | None = None,
                             **kwargs) -> list[str]:
    """Write a synthetic run file for every job of a config's campaign under ``root``.

    Paths are the campaign's ``results/runs/case~C/phi~P/seed~S.nc``; strain and transient
    are the jobs'; ``max_particles`` caps N (to keep files small); other keyword arguments go
    to :func:`write_synthetic_run`. Returns the paths written.
    """
    from .campaign import expand_campaign

    paths = []
    for job in expand_campaign(config):
        n = job.n_particles if max_particles is None else min(job.n_particles, max_particles)
        p = Path(root) / job.path
        write_synthetic_run(p, job.case, job.phi, job.seed, n_particles=n, strain=job.strain,
                            transient=job.transient, **kwargs)
        paths.append(str(p))
    return paths


# ------------------------------------------------------------------ datasets (docs/design.md)
_UNITS = {
    "eta_r": ("1", "relative viscosity"),
    "N1": ("eta0 gammadot", "first normal stress difference"),
    "N2": ("eta0 gammadot", "second normal stress difference"),
    "Pi": ("eta0 gammadot", "particle pressure"),
}


def case_names(deltas=(2, 3, 4), zetas=(0.15, 0.35, 0.5, 0.65, 0.85),
               alphas_normal=(0.05, 0.1, 0.15, 0.2),
               alphas_lognormal=(0.05, 0.1, 0.15, 0.2, 0.25, 0.3), n2000=True) -> list[str]:
    """Case names of a paper-like campaign (one N = 2000 repeat of the largest normal alpha)."""
    cases = [Case("mono")]
    cases += [Case("bidisperse", delta=d, zeta=z) for d in deltas for z in zetas]
    for fam, alphas in (("normal", alphas_normal), ("lognormal", alphas_lognormal)):
        cases += [Case(fam, alpha=a) for a in alphas]
        cases += [Case(f"eqbi_{fam}", alpha=a) for a in alphas]
    if n2000 and alphas_normal:
        cases.append(Case("normal", alpha=alphas_normal[-1], n=2000))
    return [c.name for c in cases]


def _coords(case: str, n_default: int = 1000) -> dict:
    """Case coordinates as the aggregation writes them, from :func:`synthetic_radii`."""
    n = Case.parse(case).n or n_default
    return case_coords(case, synthetic_radii(case, n))


def rheology(cases=None, phis=(0.5, 0.55, 0.58, 0.6), n_seeds=3, seed=0, tier="synthetic",
             missing=(), noise=0.05, phi_m=None) -> xr.Dataset:
    """``rheology.nc`` with the design.md schema (Maron-Pierce with :func:`synthetic_phi_m`);
    ``missing`` lists (case, phi) left unsimulated.

    ``noise``: relative scatter of each seed (0: exact means, zero errors); ``phi_m``: a law
    phi_m(coordinates dict of a case, as :func:`polysusp.analysis.aggregate.case_coords`
    writes it) replacing :func:`synthetic_phi_m`."""
    cases = list(case_names() if cases is None else cases)
    phis = np.asarray(phis, dtype=float)
    rng = np.random.default_rng(seed)
    nc, nphi = len(cases), phis.size
    mask = np.ones((nc, nphi), dtype=bool)
    for case, phi in missing:
        mask[cases.index(case), int(np.argmin(np.abs(phis - phi)))] = False
    cc = [_coords(c) for c in cases]
    law = [synthetic_phi_m(c) if phi_m is None else phi_m(k) for c, k in zip(cases, cc)]
    phim = np.array(law, dtype=float)[:, None]
    x = np.clip(phis[None, :] / phim, 0, 0.97)
    base = (1 - x) ** -2
    data_vars = {}
    for q, s in AMPLITUDE.items():
        per_seed = s * base[:, :, None] * (1 + noise * rng.standard_normal((nc, nphi, n_seeds)))
        per_seed = np.where(mask[:, :, None], per_seed, np.nan)
        mean = per_seed.mean(axis=2)
        err = per_seed.std(axis=2, ddof=1) / np.sqrt(n_seeds)
        units, long = _UNITS[q]
        data_vars[q] = (("case", "phi"), mean, {"units": units, "long_name": long})
        data_vars[f"{q}_err"] = (("case", "phi"), err, {"units": units,
                                                        "long_name": f"standard error of {long}"})
        con = 0.6 * (mean - (1 if q == "eta_r" else 0))
        data_vars[f"{q}_con"] = (("case", "phi"), con, {"units": units,
                                                        "long_name": f"contact part of {long}"})
        data_vars[f"{q}_hyd"] = (("case", "phi"), mean - con,
                                 {"units": units, "long_name": f"hydrodynamic part of {long}"})
        data_vars[f"{q}_seed"] = (("case", "phi", "seed"), per_seed,
                                  {"units": units, "long_name": f"{long} of each seed"})
    data_vars["contact_number"] = (("case", "phi"), np.where(mask, 3 + 2 * x, np.nan),
                                   {"units": "1", "long_name": "mean contact number"})
    data_vars["max_overlap"] = (("case", "phi"), np.where(mask, 0.02 * x, np.nan),
                                {"units": "1", "long_name": "maximum overlap / mean pair radius"})
    data_vars["mask"] = (("case", "phi"), mask, {"units": "1", "long_name": "simulated"})
    coords = {"case": cases, "phi": phis, "seed": np.arange(n_seeds)}
    for name in select.CASE_COORDS:
        vals = np.array([c[name] for c in cc], dtype=object if name == "family" else float)
        if name == "family":
            vals = vals.astype(str)
        coords[name] = ("case", vals, {"units": "1", "long_name": name})
    ds = xr.Dataset(data_vars, coords=coords)
    ds["phi"].attrs = {"units": "1", "long_name": "solid volume fraction"}
    ds.attrs = {"tier": tier, "error_method": "standard error over seeds",
                "provenance": "synthetic", LAYERED_ATTR: LAYERED,
                **run_parameters([MODEL_ATTRS], ["synthetic"])}
    return ds


def maron_pierce(rheo: xr.Dataset) -> xr.Dataset:
    """``maron_pierce.nc`` for the cases of ``rheo`` (phi_m of :func:`synthetic_phi_m`)."""
    cases = [str(c) for c in rheo["case"].values]
    n = np.asarray(rheo["mask"].sum("phi").values, dtype=float)
    phim = np.array([synthetic_phi_m(c) for c in cases])
    ds = xr.Dataset(
        {
            "phi_m": ("case", phim, {"units": "1", "long_name": "Maron-Pierce phi_m"}),
            "phi_m_err": ("case", np.full(len(cases), 0.003),
                          {"units": "1", "long_name": "standard error of phi_m"}),
            "chi2_red": ("case", np.ones(len(cases)), {"units": "1", "long_name": "reduced chi2"}),
            "n_points": ("case", n, {"units": "1", "long_name": "number of phi fitted"}),
        },
        coords={"case": cases, **select.case_coordinates(rheo)},
    )
    ds.attrs = {"provenance": "synthetic"}
    return ds


def particle_stress(cases=None, n=1000, phi=0.6, seed=0) -> xr.Dataset:
    """``particle_stress.nc``: per-particle stresses (NaN-padded), shaped like a^2.5 times
    the case's (1 - phi/phi_m)^-2."""
    if cases is None:
        cases = [c for c in case_names(n2000=False) if "normal" in c]
    rng = np.random.default_rng(seed)
    radius = np.full((len(cases), n), np.nan)
    for i, c in enumerate(cases):
        radius[i, :n] = synthetic_radii(c, n, seed=seed + i)
    factor = np.array([(1 - phi / synthetic_phi_m(c)) ** -2 for c in cases])[:, None]
    s_hyd = 0.2 * factor * radius**2.5 * (1 + 0.1 * rng.standard_normal(radius.shape))
    s_con = 0.3 * s_hyd
    volume = np.array([[solid_volume(r[np.isfinite(r)]) / phi] for r in radius])
    units = "eta0 gammadot <a>^3"
    ds = xr.Dataset(
        {
            "radius": (("case", "particle"), radius, {"units": "<a>", "long_name": "radius"}),
            "stress_hyd_xy": (("case", "particle"), s_hyd,
                              {"units": units, "long_name": "time-averaged 6 pi S^H_xy"}),
            "stress_con_xy": (("case", "particle"), s_con,
                              {"units": units, "long_name": "time-averaged 6 pi S^C_xy"}),
            "eta_hyd": (("case", "particle"), s_hyd / volume,
                        {"units": "1", "long_name": "per-particle hydrodynamic part of eta_r"}),
        },
        coords={"case": list(cases), "particle": np.arange(n),
                "family": ("case", np.array([Case.parse(c).family for c in cases], str),
                           {"units": "", "long_name": "family"})},
    )
    ds.attrs = {"phi": phi, "provenance": "synthetic"}
    return ds


def pair_distribution(zetas=(0.15, 0.35, 0.5, 0.65, 0.85), delta=2, nbin=40, extent=8.0,
                      seed=0) -> xr.Dataset:
    """``pair_distribution.nc``: contact rings with a compressional-quadrant excess."""
    rng = np.random.default_rng(seed)
    edges = np.linspace(-extent, extent, nbin + 1)
    xc = 0.5 * (edges[1:] + edges[:-1])
    X, Y = np.meshgrid(xc, xc, indexing="ij")
    r = np.hypot(X, Y)
    theta = np.arctan2(Y, X)
    contact = {"ss": 2.0, "ls": 1.0 + delta, "ll": 2.0 * delta}
    g = np.zeros((len(zetas), 3, nbin, nbin))
    for i, z in enumerate(zetas):
        for j, (p, rc) in enumerate(contact.items()):
            ring = (1 + 1.5 * z) * np.exp(-((r - rc) ** 2) / 0.3)
            aniso = 1 - 0.5 * np.sin(2 * theta)  # excess at theta ~ 135 deg, 315 deg
            gij = np.where(r < rc - 0.3, 0.0, 1 + ring * aniso)
            g[i, j] = gij * (1 + 0.02 * rng.standard_normal(gij.shape))
    ds = xr.Dataset(
        {"g": (("case", "pair", "x", "y"), g, {"units": "1", "long_name": "pair distribution"})},
        coords={
            "case": [Case("bidisperse", delta=delta, zeta=z).name for z in zetas],
            "pair": ["ss", "ls", "ll"],
            "x": ("x", xc, {"units": "a_s", "long_name": "flow separation"}),
            "y": ("y", xc, {"units": "a_s", "long_name": "gradient separation"}),
            "zeta": ("case", np.asarray(zetas, dtype=float), {"units": "1", "long_name": "zeta"}),
        },
    )
    ds.attrs = {"phi": 0.6, "provenance": "synthetic"}
    return ds


def claims():
    """``claims.csv`` rows (polysusp.analysis.claims.COLUMNS), one per verdict."""
    import pandas as pd

    return pd.DataFrame(
        {
            "key": ["zeta_min_d2", "phi_m_mono", "reduction_normal_a0.20", "phi_m_rises"],
            "claim": ["zeta_min for delta = 2 at phi = 0.6", "phi_m of monodisperse",
                      "eta_r reduction from mono", "phi_m rises with delta"],
            "paper_value": ["0.65-0.70", "0.624", "~0.50", "increases"],
            "null": ["no minimum inside (0, 1)", "0.64", "no reduction", "independent"],
            "our_value": [0.66, 0.60, 0.4, float("nan")],
            "error": [0.01, 0.004, 0.3, float("nan")],
            "dof": [float("inf"), 12.0, 2.0, 0.0],
            "verdict": ["reproduced", "contradicted", "inconclusive", "not run"],
            "needed_error": [0.15, 0.008, 0.25, float("nan")],
            "decision_error": [0.08, 0.02, 0.2, float("nan")],
            "criterion": ["synthetic"] * 4,
            "planned_in": ["", "", "decide tier (target claim_reduction_normal_a0.20)",
                           "no tier"],
        }
    )
