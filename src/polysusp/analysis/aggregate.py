"""Run files -> the three datasets of docs/design.md (rheology, particle_stress, pair_distribution).

Each run file is located by its path ``.../case~{case}/phi~{phi}/seed~{seed}.nc`` (falling
back to the ``case``/``phi``/``seed`` attributes). Time averages and errors follow
:mod:`polysusp.stats` (batch means within runs, the scatter of seeds where a point has at
least :data:`~polysusp.stats.MIN_SEEDS`; at phi >= :data:`SWITCHING_PHI` a point with fewer
seeds gets 0 degrees of freedom: one run there can sit in one long-lived state that its own
blocks do not see). A point's mean is over its disordered runs: a run that layered (time-averaged
S_y above :data:`~polysusp.sim.structure.LAYERED`) is left out while the point has disordered
runs (:func:`averaged_seeds`; ``n_layered`` counts them, the per-seed values keep them). Every
(case, phi) pair of the grid is present; combinations without runs are NaN with ``mask`` False.
Stresses in eta0 gammadot, lengths in mean radii (pair maps in small-particle radii).
"""

from __future__ import annotations

import dataclasses
import json
import re
import warnings
from pathlib import Path

import numpy as np
import xarray as xr

from ..case import Case
from ..errors import UserError
from ..files import read_netcdf, write_netcdf
from ..psd.moments import moments, solid_volume
from ..sim.structure import LAYERED
from ..stats import ERROR_METHOD, MIN_SEEDS, Estimate, seed_mean, time_average
from . import pairdist

OBSERVABLES = ("eta_r", "N1", "N2", "Pi")
PARTS = ("", "_hyd", "_con")
_PATH_RE = re.compile(r"case~(?P<case>[^/]+)/phi~(?P<phi>[0-9.]+)/seed~(?P<seed>\d+)\.nc$")

#: attribute of rheology.nc with the time-averaged layer order above which a point is
#: called layered (polysusp.sim.structure.LAYERED); figures and claims read it from there
LAYERED_ATTR = "layered_threshold"
#: model parameters (run-file attributes ``param_<name>``) that may differ between the runs of
#: one dataset: the stiffness rule of polysusp.sim sets kn (hence kt) per run
PER_RUN_PARAMETERS = ("param_kn", "param_kt")

#: volume fraction from which a point needs MIN_SEEDS seeds for a decidable error: near
#: jamming a small box switches between long-lived states (eta_r 220-270 vs 535-685 for
#: normal alpha = 0.15 at phi = 0.6, N = 200; docs/simulator.md "Error bars")
SWITCHING_PHI = 0.58

#: what each run cost, per seed: run-file attribute -> long_name (polysusp.sim.run; the
#: attributes of polysusp.sim.output.TIMING_ATTRS that are seconds)
RUN_COST = {
    "cpu_seconds": "CPU seconds of the run's process, start-up included, summed over the "
                   "attempts of a resumed run (NaN for run files without it)",
    "wall_seconds": "wall seconds of the run's process since its start, summed over the "
                    "attempts of a resumed run (NaN for run files without it)",
}

_LONG = {"eta_r": "relative viscosity", "N1": "first normal stress difference",
         "N2": "second normal stress difference", "Pi": "particle pressure"}
_PART_LONG = {"": "", "_hyd": " (hydrodynamic part)", "_con": " (contact part)"}


def _units(name: str) -> str:
    return "1" if name == "eta_r" else "eta0 gammadot"


def run_key(path: str | Path, ds: xr.Dataset | None = None) -> tuple[str, float, int]:
    """(case, phi, seed) of a run file from its path, else from its attributes."""
    m = _PATH_RE.search(Path(path).as_posix())
    if m:
        return m["case"], round(float(m["phi"]), 2), int(m["seed"])
    if ds is not None and {"case", "phi", "seed"} <= set(ds.attrs):
        return str(ds.attrs["case"]), round(float(ds.attrs["phi"]), 2), int(ds.attrs["seed"])
    raise UserError(f"cannot tell case, phi and seed of run file {path}; name it "
                    "case~<case>/phi~<phi>/seed~<seed>.nc")


def open_run(path: str | Path, keep: tuple[str, ...] | None = None) -> xr.Dataset:
    """Open a run file into memory (closing it), with a clear error if unreadable.

    ``keep``: load only these variables (and coordinates), to spare memory over many runs.
    """
    ds = read_netcdf(path, "run file")
    if keep is not None:
        ds = ds[[v for v in keep if v in ds.variables and v not in ds.coords]]
    return ds


def case_coords(case: str, radii: np.ndarray) -> dict[str, object]:
    """Coordinates describing a case: family, delta, zeta, zeta_realised, alpha, skewness, N.

    delta and zeta come from the name (bidisperse) or from the two radii (equivalent
    bidisperse); ``zeta_realised`` is the large-particle volume fraction of the actual radii
    (integer particle numbers shift it at small N); alpha is nominal for the polydisperse
    families and realised otherwise; skewness is realised. NaN where not applicable.
    """
    c = Case.parse(case)
    fam = c.family
    mom = moments(radii)
    out = {"family": fam, "delta": np.nan, "zeta": np.nan, "zeta_realised": np.nan,
           "alpha": mom["alpha"], "skewness": mom["skewness"], "n_particles": float(len(radii))}
    r = np.asarray(radii, float)
    a_s, a_l = r.min(), r.max()
    if fam in ("bidisperse", "eqbi_normal", "eqbi_lognormal"):
        large = r > 0.5 * (a_s + a_l)
        out["zeta_realised"] = float(np.sum(r[large] ** 3) / np.sum(r**3))
    if fam == "mono":
        out.update(delta=1.0, alpha=0.0)
    elif fam == "bidisperse":
        out.update(delta=c.delta, zeta=c.zeta)
    else:
        out["alpha"] = c.alpha
        if c.equivalent:
            out["delta"] = float(a_l / a_s)
            out["zeta"] = out["zeta_realised"]
    return out


def _provenance(paths: list[str], runs: list[xr.Dataset]) -> str:
    items = []
    for p, ds in zip(paths, runs):
        items.append({"file": str(p), "version": str(ds.attrs.get("polysusp_version", "?")),
                      "git_commit": str(ds.attrs.get("git_commit", "?"))})
    return json.dumps(items)


def _provenance_by_case(by_case: dict, cases: list[str]) -> str:
    """:func:`_provenance` of the runs of :func:`_group_by_case`, in the order of ``cases``."""
    runs = [(p, ds) for c in cases for p, ds, _ in by_case[c]]
    return _provenance([p for p, _ in runs], [ds for _, ds in runs])


def _same(a, b) -> bool:
    if a is None or b is None or isinstance(a, str) or isinstance(b, str):
        return a == b
    return bool(np.array_equal(np.asarray(a), np.asarray(b)))


def run_parameters(attrs: list[dict], names: list[str]) -> dict:
    """The model parameters ``param_<name>`` recorded by the runs (attribute dicts ``attrs``,
    described by ``names`` in errors), except :data:`PER_RUN_PARAMETERS`. Every run must
    record the same ones with the same values (one model per dataset), else UserError."""
    common: dict | None = None
    for at, name in zip(attrs, names):
        params = {k: v for k, v in at.items()
                  if k.startswith("param_") and k not in PER_RUN_PARAMETERS}
        if common is None:
            common, first = params, name
            continue
        for key in sorted(set(common) | set(params)):
            a, b = common.get(key), params.get(key)
            if not _same(a, b):
                raise UserError(
                    f"run files disagree on model parameter {key[len('param_'):]}: "
                    f"{'not recorded' if a is None else a} in {first}, "
                    f"{'not recorded' if b is None else b} in {name}; a dataset needs runs of "
                    "one model (config simulation.model), rerun the odd ones")
    return dict(common or {})


def layered_threshold(rheology: xr.Dataset) -> float:
    """The layer order above which a point of ``rheology`` is layered (its attribute)."""
    if LAYERED_ATTR not in rheology.attrs:
        raise UserError(f"rheology dataset has no {LAYERED_ATTR} attribute; rebuild it "
                        "(rule aggregate_rheology)")
    return float(rheology.attrs[LAYERED_ATTR])


def _var(data, dims, name, units, long_name):
    return xr.Variable(dims, data, {"units": units, "long_name": long_name})


def build_rheology(
    run_files: list[str],
    tier: str = "unknown",
    transient: float | None = None,
    cases: list[str] | None = None,
    phis: list[float] | None = None,
) -> xr.Dataset:
    """rheology dataset (case x phi, raw values per seed) from run files.

    ``transient`` overrides each run's ``transient`` attribute. ``cases``/``phis`` fix the
    grid (default: what the run files contain); grid points without runs are masked.
    """
    if not run_files:
        raise UserError("no run files given to aggregate")
    names = [o + p for o in OBSERVABLES for p in PARTS] + ["contact_number", "max_overlap"]
    runs = [open_run(p, keep=(*names, "radius", "layer_order")) for p in run_files]
    keys = [run_key(p, ds) for p, ds in zip(run_files, runs)]
    case_list = sorted(set(cases or []) | {k[0] for k in keys})
    phi_list = sorted({round(float(p), 2) for p in (phis or [])} | {k[1] for k in keys})
    seed_list = sorted({k[2] for k in keys})
    nc, npf, ns = len(case_list), len(phi_list), len(seed_list)
    ci = {c: i for i, c in enumerate(case_list)}
    pi = {p: i for i, p in enumerate(phi_list)}
    si = {s: i for i, s in enumerate(seed_list)}

    runs_of: dict[tuple[str, int, int], list[Estimate]] = {}
    seed_vals = {n: np.full((nc, npf, ns), np.nan) for n in names}
    seed_errs = {n: np.full((nc, npf, ns), np.nan) for n in OBSERVABLES}
    tau = np.full((nc, npf, ns), np.nan)
    layer = np.full((nc, npf, ns), np.nan)
    cost = {name: np.full((nc, npf, ns), np.nan) for name in RUN_COST}
    coords: dict[str, dict] = {}
    for (case, phi, seed), ds in zip(keys, runs):
        t = float(ds.attrs.get("transient", 0.0)) if transient is None else float(transient)
        strain = ds["strain"].values
        i, j, k = ci[case], pi[phi], si[seed]
        for n in names:
            if n not in ds:
                raise UserError(f"run file for {case} phi={phi:.2f} seed={seed} lacks {n}")
            est = time_average(ds[n].values, strain, t)
            runs_of.setdefault((n, i, j), []).append((k, est))
            seed_vals[n][i, j, k] = est.mean
            if n in seed_errs:
                seed_errs[n][i, j, k] = est.err
            if n == "eta_r":
                tau[i, j, k] = est.tau
        for name in RUN_COST:  # run files written before they were recorded: NaN
            cost[name][i, j, k] = float(ds.attrs.get(name, np.nan))
        if "layer_order" in ds:  # run files written before it was stored: NaN
            after = strain >= t - 1e-9
            if after.any():
                layer[i, j, k] = float(np.mean(ds["layer_order"].values[after]))
        if case not in coords:
            coords[case] = case_coords(case, ds["radius"].values)

    mean = {n: np.full((nc, npf), np.nan) for n in names}
    err = {n: np.full((nc, npf), np.nan) for n in names}
    dof = {n: np.zeros((nc, npf)) for n in OBSERVABLES}
    nseed = np.zeros((nc, npf), int)
    nlayered = np.zeros((nc, npf), int)
    layer_point = np.full((nc, npf), np.nan)
    seeds_of: dict[tuple[int, int], list[int]] = {}
    for case, phi, seed in keys:
        seeds_of.setdefault((ci[case], pi[phi]), []).append(si[seed])
    kept = {ij: averaged_seeds(seeds, layer[ij]) for ij, seeds in seeds_of.items()}
    for (i, j), seeds in seeds_of.items():
        nlayered[i, j] = len(seeds) - len(kept[i, j])
        orders = layer[i, j, sorted(kept[i, j])]
        if np.isfinite(orders).any():
            layer_point[i, j] = float(np.nanmax(orders))
    for (n, i, j), lst in runs_of.items():
        st = point_estimate([est for k, est in lst if k in kept[i, j]], phi_list[j])
        mean[n][i, j], err[n][i, j] = st.mean, st.err
        if n in dof:
            dof[n][i, j] = st.dof
        if n == "eta_r":
            nseed[i, j] = st.n_seeds
    mask = np.zeros((nc, npf), bool)
    for i, j in seeds_of:
        mask[i, j] = True

    data = {}
    for o in OBSERVABLES:
        for p in PARTS:
            n = o + p
            ln = _LONG[o] + _PART_LONG[p]
            data[n] = _var(mean[n], ("case", "phi"), n, _units(o), ln)
            data[n + "_err"] = _var(err[n], ("case", "phi"), n, _units(o),
                                    f"standard error of {ln}")
        data[o + "_dof"] = _var(dof[o], ("case", "phi"), o, "1",
                                f"degrees of freedom of the error of {_LONG[o]} (0: the "
                                "error may not decide a verdict; polysusp.stats)")
        data[o + "_seed"] = _var(seed_vals[o], ("case", "phi", "seed"), o, _units(o),
                                 f"{_LONG[o]}, per seed")
        data[o + "_seed_err"] = _var(seed_errs[o], ("case", "phi", "seed"), o, _units(o),
                                     f"standard error of {_LONG[o]}, per seed")
    data["contact_number"] = _var(mean["contact_number"], ("case", "phi"), "", "1",
                                  "mean contact number (2 contacts / N)")
    data["max_overlap"] = _var(mean["max_overlap"], ("case", "phi"), "", "1",
                               "time-averaged largest overlap / mean radius")
    data["n_seeds"] = _var(nseed, ("case", "phi"), "", "1", "number of seeds averaged")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN (case, phi): NaN
        tau_mean = np.nanmean(tau, axis=2)
    data["eta_r_tau"] = _var(tau_mean, ("case", "phi"), "", "strain",
                             "integrated autocorrelation time of eta_r (mean over seeds)")
    data["layer_order"] = _var(layer_point, ("case", "phi"), "", "1",
                               "post-transient mean of the layer structure factor S_y "
                               "(largest over the seeds averaged; polysusp.sim.structure): "
                               f"2-3 disordered, > {LAYERED:g} layered; NaN for run files "
                               "without it")
    data["layer_order_seed"] = _var(layer, ("case", "phi", "seed"), "", "1",
                                    "post-transient mean of the layer structure factor S_y, "
                                    "per seed")
    data["n_layered"] = _var(nlayered, ("case", "phi"), "", "1",
                             f"runs left out of the point's mean for layering (S_y > "
                             f"{LAYERED:g}) while disordered runs of it exist")
    for name, long_name in RUN_COST.items():
        data[name] = _var(cost[name], ("case", "phi", "seed"), name, "s", long_name)
    data["mask"] = _var(mask, ("case", "phi"), "", "1", "True where simulated")
    cc = {}
    fill = {"family": "", "delta": np.nan, "zeta": np.nan, "zeta_realised": np.nan,
            "alpha": np.nan, "skewness": np.nan, "n_particles": np.nan}
    units = {"family": "", "delta": "1", "zeta": "1", "zeta_realised": "1", "alpha": "1",
             "skewness": "1", "n_particles": "1"}
    longs = {"family": "case family", "delta": "size ratio a_l/a_s",
             "zeta": "large-particle volume fraction phi_l/phi",
             "zeta_realised": "phi_l/phi of the simulated radii",
             "alpha": "polydispersity std(a)/<a>", "skewness": "skewness of radii",
             "n_particles": "number of particles"}
    for key in fill:
        vals = []
        for c in case_list:
            if c in coords:
                vals.append(coords[c][key])
            else:
                vals.append(Case.parse(c).coords().get(key, np.nan))
        arr = np.array(vals, dtype=object if key == "family" else float)
        if key == "family":
            arr = arr.astype(str)
        cc[key] = ("case", arr, {"units": units[key], "long_name": longs[key]})
    ds = xr.Dataset(
        data,
        coords={"case": case_list, "phi": ("phi", np.array(phi_list),
                {"units": "1", "long_name": "solid volume fraction"}),
                "seed": ("seed", np.array(seed_list), {"units": "1", "long_name": "seed"}),
                **cc},
        attrs={"tier": tier, "error_method": ERROR_METHOD, "switching_phi": SWITCHING_PHI,
               "min_seeds": MIN_SEEDS, "provenance": _provenance(run_files, runs),
               LAYERED_ATTR: LAYERED,
               **run_parameters([ds.attrs for ds in runs],
                                [f"{c} phi={p:.2f} seed={s}" for c, p, s in keys])},
    )
    return ds


def averaged_seeds(seeds: list[int], order: np.ndarray) -> set[int]:
    """The seeds (indices into ``order``, the runs' time-averaged layer order S_y) whose runs
    enter a point's mean: those not layered (S_y <= :data:`~polysusp.sim.structure.LAYERED`,
    or not recorded). A layered run is another state of the box (shear-induced layers), not a
    sample of the disordered suspension the paper describes; if every run of the point
    layered, all of them (the point is then layered and flagged as such)."""
    disordered = {k for k in seeds if not order[k] > LAYERED}
    return disordered or set(seeds)


def point_estimate(runs: list[Estimate], phi: float) -> Estimate:
    """The estimate of one (case, phi) point from its runs' (:func:`polysusp.stats.seed_mean`),
    with 0 degrees of freedom at phi >= :data:`SWITCHING_PHI` when it has fewer than
    :data:`~polysusp.stats.MIN_SEEDS` seeds (module docstring)."""
    st = seed_mean(runs)
    if phi >= SWITCHING_PHI - 1e-9 and st.n_seeds < MIN_SEEDS:
        st = dataclasses.replace(st, dof=0.0)
    return st


def layered_points(rheology: xr.Dataset, cases=None, phis=None) -> list[tuple[str, float, float]]:
    """(case, phi, S_y) of the simulated points whose time-averaged ``layer_order`` exceeds
    the dataset's :func:`layered_threshold` (shear-induced layering lowers eta_r), restricted
    to ``cases`` and ``phis`` when given. Empty for datasets without ``layer_order``."""
    if "layer_order" not in rheology:
        return []
    threshold = layered_threshold(rheology)
    names = [str(c) for c in rheology["case"].values]
    all_phi = np.asarray(rheology["phi"].values, dtype=float)
    order = np.asarray(rheology["layer_order"].values, dtype=float)
    mask = np.asarray(rheology["mask"].values, dtype=bool)
    keep_phi = np.ones(all_phi.size, bool) if phis is None else np.array(
        [np.any(np.isclose(p, list(phis), atol=1e-6)) for p in all_phi], dtype=bool)
    wanted = set(names) if cases is None else {str(c) for c in cases}
    return [(c, float(all_phi[j]), float(order[i, j]))
            for i, c in enumerate(names) if c in wanted
            for j in range(all_phi.size)
            if mask[i, j] and keep_phi[j] and np.isfinite(order[i, j])
            and order[i, j] > threshold]


def left_out_runs(rheology: xr.Dataset) -> list[tuple[str, float, int]]:
    """(case, phi, runs) of the points whose mean left out layered runs (``n_layered`` > 0,
    :func:`averaged_seeds`). Empty for datasets without ``n_layered``."""
    if "n_layered" not in rheology:
        return []
    names = [str(c) for c in rheology["case"].values]
    phis = np.asarray(rheology["phi"].values, dtype=float)
    count = np.asarray(rheology["n_layered"].values, dtype=int)
    return [(c, float(phis[j]), int(count[i, j])) for i, c in enumerate(names)
            for j in range(phis.size) if count[i, j] > 0]


def _group_by_case(run_files: list[str]) -> dict[str, list[tuple[str, xr.Dataset, float]]]:
    out: dict[str, list] = {}
    for p in run_files:
        ds = open_run(p)
        case, phi, _ = run_key(p, ds)
        out.setdefault(case, []).append((p, ds, phi))
    return out


def build_particle_stress(run_files: list[str], tier: str = "unknown") -> xr.Dataset:
    """Per-particle time-averaged xy stresslets vs radius (seeds concatenated, NaN-padded).

    ``eta_hyd`` is the particle's contribution to eta_r, 6 pi S^H_xy / V with V the box
    volume sum(4/3 pi a^3)/phi; ``eta_con`` likewise for contacts.
    """
    if not run_files:
        raise UserError("no run files given for the particle-stress dataset")
    by_case = _group_by_case(run_files)
    phis = {round(phi, 2) for lst in by_case.values() for _, _, phi in lst}
    if len(phis) != 1:
        raise UserError(f"particle-stress runs must share one phi, got {sorted(phis)}")
    phi = phis.pop()
    cases = sorted(by_case)
    cols: dict[str, list[np.ndarray]] = {k: [] for k in
                                         ("radius", "stress_hyd_xy", "stress_con_xy",
                                          "eta_hyd", "eta_con", "seed")}
    for c in cases:
        parts = {k: [] for k in cols}
        for p, ds, _ in by_case[c]:
            comp = [str(x) for x in ds["component"].values] if "component" in ds.coords else None
            ixy = comp.index("xy") if comp else 1
            a = ds["radius"].values
            vol = solid_volume(a) / phi
            sh = ds["stress_hyd"].values[:, ixy]
            sc = ds["stress_con"].values[:, ixy]
            parts["radius"].append(a)
            parts["stress_hyd_xy"].append(sh)
            parts["stress_con_xy"].append(sc)
            parts["eta_hyd"].append(sh / vol)
            parts["eta_con"].append(sc / vol)
            parts["seed"].append(np.full(a.size, float(run_key(p, ds)[2])))
        for k, lst in cols.items():
            lst.append(np.concatenate(parts[k]))
    npart = max(x.size for x in cols["radius"])
    meta = {"radius": ("mean radius", "particle radius"),
            "stress_hyd_xy": ("eta0 gammadot a^3", "time-averaged 6 pi S^H_xy of the particle"),
            "stress_con_xy": ("eta0 gammadot a^3", "time-averaged 6 pi S^C_xy of the particle"),
            "eta_hyd": ("1", "particle contribution to eta_r, 6 pi S^H_xy / V"),
            "eta_con": ("1", "particle contribution to eta_r, 6 pi S^C_xy / V"),
            "seed": ("1", "seed of the run the particle belongs to")}
    data = {}
    for k, lst in cols.items():
        arr = np.full((len(cases), npart), np.nan)
        for i, x in enumerate(lst):
            arr[i, : x.size] = x
        data[k] = xr.Variable(("case", "particle"), arr,
                              {"units": meta[k][0], "long_name": meta[k][1]})
    fams = [Case.parse(c).family for c in cases]
    return xr.Dataset(
        data,
        coords={"case": cases, "particle": np.arange(npart),
                "family": ("case", np.array(fams, str), {"units": "", "long_name": "family"})},
        attrs={"phi": phi, "tier": tier, "provenance": _provenance_by_case(by_case, cases),
            "method": "per-particle stresslets time-averaged after the transient by the "
                      "simulator; seeds concatenated along particle"},
    )


def build_pair_distribution(run_files: list[str], tier: str = "unknown") -> xr.Dataset:
    """g_ij(x, y) per case (histograms summed over seeds), x/y in small-particle radii.

    Cases whose cells differ (the histogram range depends on the box) are linearly
    interpolated onto the widest case's grid; points outside a case's range are NaN, and
    pair types a case lacks (``ls``, ``ll`` of a monodisperse run) are NaN.
    """
    if not run_files:
        raise UserError("no run files given for the pair-distribution dataset")
    by_case = _group_by_case(run_files)
    cases = sorted(by_case)
    maps = [pairdist.pair_g([ds for _, ds, _ in by_case[c]]) for c in cases]
    pairs = ["ss", "ls", "ll"]
    pairs += sorted({str(p) for m in maps for p in m.pair.values} - set(pairs))
    ref = max(maps, key=lambda m: (float(m.x.max() - m.x.min()), m.x.size))
    aligned = []
    for g in maps:
        same = g.x.size == ref.x.size and np.allclose(g.x, ref.x) and np.allclose(g.y, ref.y)
        g = g.assign_coords(x=ref.x, y=ref.y) if same else g.interp(x=ref.x, y=ref.y)
        aligned.append(g.reindex(pair=pairs))
    g = xr.concat(aligned, dim=xr.DataArray(cases, dims="case", name="case"))
    g.attrs = ref.attrs
    zetas = []
    phis = []
    for c in cases:
        zeta = Case.parse(c).zeta
        zetas.append(np.nan if zeta is None else zeta)
        phis.append(by_case[c][0][2])
    ds = xr.Dataset(
        {"g": g},
        coords={"zeta": ("case", np.array(zetas, float), {"units": "1",
                         "long_name": "large-particle volume fraction"}),
                "phi_case": ("case", np.array(phis, float), {"units": "1",
                             "long_name": "solid volume fraction"})},
        attrs={"tier": tier, "provenance": _provenance_by_case(by_case, cases),
            "method": "g = sum over seeds of pair_hist / sum of pair_norm (ideal-gas count "
                      "per cell); cells in small-particle radii; slab |z| < a_s"},
    )
    ds["x"].attrs = {"units": "small-particle radius", "long_name": "flow separation x/a_s"}
    ds["y"].attrs = {"units": "small-particle radius", "long_name": "gradient separation y/a_s"}
    ds["pair"].attrs = {"long_name": "species pair (ss small-small, ls large-small, ll large-large)"}
    return ds


def write_dataset(ds: xr.Dataset, path: str | Path) -> None:
    """Write a dataset to netCDF (netcdf4 engine), creating the directory."""
    write_netcdf(ds, path)
