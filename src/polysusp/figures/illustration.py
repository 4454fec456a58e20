"""Figure 1: a normal-distribution suspension beside its equivalent bidisperse suspension.

Inputs: two run files (``results/runs/case~.../phi~.../seed~S.nc``); only ``radius``
(particle), ``snapshot_x`` (snapshot, particle, xyz) [<a>], ``snapshot_strain`` and the box
attributes are read. Each panel is the slice of the periodic cell by the plane y = Ly/2
(flow-vorticity plane, which no Lees-Edwards shift crosses): a sphere of radius a at height
dy from the plane appears as a disc of radius sqrt(a^2 - dy^2), coloured by a (one colour
scale shared by both panels). Discs crossing the cell edges are drawn with their periodic
images and clipped to the cell.
"""

from __future__ import annotations

import matplotlib as mpl
import numpy as np
import xarray as xr
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle, Rectangle

from ..errors import UserError
from . import style

AXES = {"x": 0, "y": 1, "z": 2}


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


def slice_discs(x: np.ndarray, a: np.ndarray, box: np.ndarray, normal: str = "y",
                offset: float | None = None) -> dict:
    """Discs cut by the plane ``normal`` = ``offset`` (default mid-cell) from spheres at
    ``x`` (N, 3) with radii ``a``: in-plane centres (M, 2) with periodic images, sliced radii
    (M,), true radii (M,), and the index of the sphere of each disc."""
    k = AXES[normal]
    u, v = [i for i in range(3) if i != k]
    L = np.asarray(box, dtype=float)
    if offset is None:
        offset = 0.5 * L[k]
    d = x[:, k] - offset
    d -= L[k] * np.round(d / L[k])
    hit = np.abs(d) < a
    idx = np.nonzero(hit)[0]
    r = np.sqrt(a[idx] ** 2 - d[idx] ** 2)
    centres, radii, owner = [], [], []
    for su in (-1, 0, 1):
        for sv in (-1, 0, 1):
            cu = np.mod(x[idx, u], L[u]) + su * L[u]
            cv = np.mod(x[idx, v], L[v]) + sv * L[v]
            inside = (cu + r > 0) & (cu - r < L[u]) & (cv + r > 0) & (cv - r < L[v])
            centres.append(np.column_stack([cu[inside], cv[inside]]))
            radii.append(r[inside])
            owner.append(idx[inside])
    owner = np.concatenate(owner)
    return {"centre": np.concatenate(centres), "slice_radius": np.concatenate(radii),
            "radius": a[owner], "particle": owner, "extent": (L[u], L[v]),
            "axes": ("xyz"[u], "xyz"[v])}


def choose_runs(runs, family: str = "normal", alpha: float = 0.2, phi: float = 0.6,
                seed: int | None = None) -> dict:
    """Pick the two runs of the figure from ``runs`` (tuples case, phi, seed of a campaign):
    ``<family>_a<alpha>`` and ``eqbi_<family>_a<alpha>`` at ``phi`` and the same seed (the
    smallest, unless ``seed``). When the tier lacks them, the nearest available pair (same
    family first, then the other family; closest alpha, then phi) with a note. Returns
    {poly: (case, phi, seed), eqbi: (...), labels, notes}; UserError if no pair exists."""
    from .select import alpha_of, family_of, is_finite_size_repeat

    have = {(str(c), round(float(p), 4), int(s)) for c, p, s in runs}
    pairs = []
    for c, p, s in have:
        fam = family_of(c)
        if fam not in ("normal", "lognormal") or is_finite_size_repeat(c):
            continue
        if (f"eqbi_{c}", p, s) in have and (seed is None or s == seed):
            pairs.append((fam != family, abs(alpha_of(c) - alpha), abs(p - phi), s, c, p))
    if not pairs:
        raise UserError("the campaign has no polydisperse run with its equivalent bidisperse "
                        "run at the same phi and seed; figure 1 needs one (campaign config)")
    _, _, _, s, c, p = min(pairs)
    fam = family_of(c)
    notes = []
    want = f"{family}_a{alpha:.2f}"
    if c != want or abs(p - phi) > 1e-9:
        notes.append(f"{want} at phi = {phi:g} not in this tier; shown: {c} at phi = {p:g}")
    name = "log-normal" if fam == "lognormal" else "normal"
    return {"poly": (c, p, s), "eqbi": (f"eqbi_{c}", p, s), "notes": notes,
            "labels": (rf"{name}, $\alpha = {alpha_of(c):.2f}$", "equivalent bidisperse")}


def runs_for_config(config: dict) -> dict:
    """:func:`choose_runs` for a workflow config (its campaign and ``figures.illustration``),
    with the run-file paths ``poly_path`` and ``eqbi_path`` added."""
    from ..analysis.campaign import expand_campaign, run_path

    opt = (config.get("figures") or {}).get("illustration") or {}
    runs = [(j.case, j.phi, j.seed) for j in expand_campaign(config)]
    out = choose_runs(runs, opt.get("family", "normal"), opt.get("alpha", 0.2),
                      opt.get("phi", 0.6), opt.get("seed"))
    out["poly_path"] = run_path(*out["poly"])
    out["eqbi_path"] = run_path(*out["eqbi"])
    return out


def _panel(run: xr.Dataset, snapshot: int, label: str) -> dict:
    for name in ("radius", "snapshot_x"):
        if name not in run.variables:
            raise UserError(f"run file has no {name!r}; regenerate it with polysusp simulate")
    xs = np.asarray(run["snapshot_x"].values, dtype=float)
    if xs.ndim != 3 or xs.shape[0] == 0:
        raise UserError("run file holds no snapshot; run polysusp simulate with snapshots")
    a = np.asarray(run["radius"].values, dtype=float)
    box = box_of(run)
    out = slice_discs(xs[snapshot], a, box)
    strain = (float(np.asarray(run["snapshot_strain"].values)[snapshot])
              if "snapshot_strain" in run.variables else np.nan)
    out.update(label=label, strain=strain, n=int(a.size), all_radii=a,
               phi=float(np.sum(4 / 3 * np.pi * a**3) / np.prod(box)))
    return out


def prepare(run_poly: xr.Dataset, run_eqbi: xr.Dataset, snapshot: int = -1,
            labels=("normal", "equivalent bidisperse"), notes=()) -> dict:
    """Two slice panels and the shared colour range (min, max radius of both systems);
    ``notes`` (e.g. from :func:`choose_runs`) are carried to the figure."""
    panels = [_panel(run_poly, snapshot, labels[0]), _panel(run_eqbi, snapshot, labels[1])]
    lo = min(float(p["all_radii"].min()) for p in panels)
    hi = max(float(p["all_radii"].max()) for p in panels)
    return {"panels": panels, "vmin": lo, "vmax": hi, "notes": list(notes)}


def plot(prepared: dict, out_pdf, out_png) -> None:
    """Two square slices side by side with one colour bar of the radius."""
    fig, axes = style.figure(ncols=2, nrows=1, width=5.2, aspect=1.0)
    norm = mpl.colors.Normalize(prepared["vmin"], prepared["vmax"])
    cmap = mpl.colormaps["viridis"]
    for k, (ax, p) in enumerate(zip(axes, prepared["panels"])):
        Lu, Lv = p["extent"]
        frame = Rectangle((0, 0), Lu, Lv, fill=False, lw=0.8, color="k")
        ax.add_patch(frame)
        discs = PatchCollection([Circle(tuple(c), r) for c, r in
                                 zip(p["centre"], p["slice_radius"])],
                                cmap=cmap, norm=norm, edgecolor="k", linewidth=0.2)
        discs.set_array(p["radius"])
        discs.set_clip_path(frame)
        ax.add_collection(discs)
        ax.set_xlim(0, Lu)
        ax.set_ylim(0, Lv)
        ax.set_aspect("equal")
        ax.minorticks_off()
        ax.set_xlabel(rf"${p['axes'][0]}/\langle a\rangle$")
        ax.set_ylabel(rf"${p['axes'][1]}/\langle a\rangle$")
        ax.set_title(f"{'ab'[k]}) {p['label']}, $N = {p['n']}$", fontsize=8)
    sm = mpl.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=axes, shrink=0.9, label=style.label("radius"))
    style.figure_note(fig, prepared["notes"])
    style.save_figure(fig, out_pdf, out_png)


def make(run_poly: str, run_eqbi: str, out_pdf: str, out_png: str, **options) -> dict:
    """Read the two run files (only radius, snapshots and box), prepare and plot."""
    keep = ["radius", "snapshot_x", "snapshot_strain"]
    with xr.open_dataset(run_poly) as a, xr.open_dataset(run_eqbi) as b:
        pa = a[[v for v in keep if v in a.variables]].load()
        pb = b[[v for v in keep if v in b.variables]].load()
        pa.attrs, pb.attrs = dict(a.attrs), dict(b.attrs)
    labels = tuple(options.pop("labels", None) or ("normal", "equivalent bidisperse"))
    prepared = prepare(pa, pb, labels=labels, **options)
    plot(prepared, out_pdf, out_png)
    return prepared
