"""Figure 1's data: the two run files the paper's illustration slices, as one small dataset.

:func:`choose_runs` picks a polydisperse run and its equivalent bidisperse run (same phi and
seed) from a campaign; :func:`build_illustration` copies their radii, snapshots and boxes into
``illustration.nc``, with the panel labels and the notes saying what the tier lacks.

Layout, for each panel ``p`` of :data:`PANELS`: ``p_radius`` (p_particle) [<a>],
``p_snapshot_x`` (p_snapshot, p_particle, xyz) [<a>], ``p_snapshot_strain`` (p_snapshot),
``p_box`` (xyz) [<a>]; attributes ``p_case``, ``p_phi``, ``p_seed``, ``p_label``, and
``notes`` (a JSON list of strings) and ``tier``.
"""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from ..case import Case
from ..errors import UserError

#: the two panels of figure 1: the polydisperse suspension and its equivalent bidisperse one
PANELS = ("poly", "eqbi")


def choose_runs(runs, family: str = "normal", alpha: float = 0.2, phi: float = 0.6,
                seed: int | None = None) -> dict:
    """Pick the two runs of the figure from ``runs`` (tuples case, phi, seed of a campaign):
    ``<family>_a<alpha>`` and ``eqbi_<family>_a<alpha>`` at ``phi`` and the same seed (the
    smallest, unless ``seed``). When the tier lacks them, the nearest available pair (the
    campaign's own N first, then a case with an ``_N<n>`` suffix; same family, then the other;
    closest alpha, then phi) with a note. Returns
    {poly: (case, phi, seed), eqbi: (...), labels, notes}; UserError if no pair exists."""
    have = {(str(c), round(float(p), 4), int(s)) for c, p, s in runs}
    pairs = []
    for c, p, s in have:
        info = Case.parse(c)
        if info.family not in ("normal", "lognormal"):
            continue
        if (info.as_equivalent().name, p, s) in have and (seed is None or s == seed):
            pairs.append((info.n is not None, info.family != family, abs(info.alpha - alpha),
                          abs(p - phi), s, c, p))
    if not pairs:
        raise UserError("the campaign has no polydisperse run with its equivalent bidisperse "
                        "run at the same phi and seed; figure 1 needs one (campaign config)")
    *_, s, c, p = min(pairs)
    info = Case.parse(c)
    notes = []
    want = Case(family, alpha=alpha).name
    if c != want or abs(p - phi) > 1e-9:
        notes.append(f"{want} at phi = {phi:g} and its equivalent not both in this tier; "
                     f"shown: {c} at phi = {p:g}")
    name = "log-normal" if info.family == "lognormal" else "normal"
    return {"poly": (c, p, s), "eqbi": (info.as_equivalent().name, p, s), "notes": notes,
            "labels": (rf"{name}, $\alpha = {info.alpha:.2f}$", "equivalent bidisperse")}


def runs_for_config(config: dict) -> dict:
    """:func:`choose_runs` for a validated workflow config (its campaign and
    ``figures.illustration``), with the run-file paths ``poly_path`` and ``eqbi_path``."""
    from .campaign import expand_campaign, run_path

    opt = config["figures"]["illustration"]
    runs = [(j.case, j.phi, j.seed) for j in expand_campaign(config)]
    out = choose_runs(runs, opt["family"], opt["alpha"], opt["phi"], opt["seed"])
    out["poly_path"] = run_path(*out["poly"])
    out["eqbi_path"] = run_path(*out["eqbi"])
    return out


def box_of(run: xr.Dataset) -> np.ndarray:
    """Box lengths (Lx, Ly, Lz) [<a>] from the run-file attributes (``box`` as three
    numbers, or ``box_lx``, ``box_ly``, ``box_lz`` as ``polysusp simulate`` writes them)."""
    at = run.attrs
    if "box" in at:
        b = np.atleast_1d(np.asarray(at["box"], dtype=float))
        if b.size == 3:
            return b
    for keys in (("box_lx", "box_ly", "box_lz"), ("Lx", "Ly", "Lz")):
        if all(k in at for k in keys):
            return np.array([float(at[k]) for k in keys])
    raise UserError("run file has no box attributes (box or Lx, Ly, Lz); "
                    "regenerate it with polysusp simulate")


def _panel_vars(run: xr.Dataset, p: str, path: str) -> dict:
    for name in ("radius", "snapshot_x", "snapshot_strain"):
        if name not in run.variables:
            raise UserError(f"run file {path} has no {name!r}; regenerate it with polysusp "
                            "simulate (with snapshots)")
    x = run["snapshot_x"]
    if x.ndim != 3 or x.shape[0] == 0:
        raise UserError(f"run file {path} holds no snapshot; run polysusp simulate with "
                        "snapshots")
    part, snap = f"{p}_particle", f"{p}_snapshot"
    return {
        f"{p}_radius": ((part,), run["radius"].values, {"units": "mean radius",
                                                        "long_name": "particle radius"}),
        f"{p}_snapshot_x": ((snap, part, "xyz"), x.values,
                            {"units": "mean radius", "long_name": "positions"}),
        f"{p}_snapshot_strain": ((snap,), run["snapshot_strain"].values,
                                 {"units": "strain", "long_name": "snapshot strain"}),
        f"{p}_box": (("xyz",), box_of(run), {"units": "mean radius",
                                             "long_name": "box lengths Lx, Ly, Lz"}),
    }


def build_illustration(run_poly: str, run_eqbi: str, choice: dict,
                       tier: str = "unknown") -> xr.Dataset:
    """The illustration dataset of the two run files of ``choice`` (:func:`choose_runs`)."""
    data, attrs = {}, {"tier": tier, "notes": json.dumps(list(choice["notes"]))}
    for p, path, label in zip(PANELS, (run_poly, run_eqbi), choice["labels"]):
        with xr.open_dataset(path, engine="netcdf4") as run:
            data.update(_panel_vars(run.load(), p, path))
        case, phi, seed = choice[p]
        attrs.update({f"{p}_case": str(case), f"{p}_phi": float(phi), f"{p}_seed": int(seed),
                      f"{p}_label": str(label)})
    return xr.Dataset({k: xr.Variable(*v) for k, v in data.items()},
                      coords={"xyz": ["x", "y", "z"]}, attrs=attrs)


def panels(ds: xr.Dataset) -> tuple[list[xr.Dataset], list[str], list[str]]:
    """The two panels of an illustration dataset as run-like datasets (``radius``,
    ``snapshot_x``, ``snapshot_strain``, attribute ``box``), their labels and the notes."""
    out = []
    for p in PANELS:
        if f"{p}_radius" not in ds.variables:
            raise UserError(f"illustration dataset has no {p}_radius; rebuild it "
                            "(rule aggregate_illustration)")
        out.append(xr.Dataset(
            {"radius": ("particle", ds[f"{p}_radius"].values),
             "snapshot_x": (("snapshot", "particle", "xyz"), ds[f"{p}_snapshot_x"].values),
             "snapshot_strain": ("snapshot", ds[f"{p}_snapshot_strain"].values)},
            attrs={"box": np.asarray(ds[f"{p}_box"].values, dtype=float)}))
    labels = [str(ds.attrs[f"{p}_label"]) for p in PANELS]
    return out, labels, list(json.loads(ds.attrs["notes"]))
