"""Configuration and radius files: the LF_DEM text format and radius lists (docs/model.md app. B).

LF_DEM configuration file (text)::

    # np1 np2 vf lx ly lz vf1 vf2 disp
    # 147 53 0.45 13.9626 13.9626 13.9626 0.225 0.225 0
    x y z a            (one line per particle, LF_DEM axes: x flow, y vorticity, z gradient)

LF_DEM's gradient axis is z, ours is y: reading and writing swap the y and z columns of the
positions and ``ly <-> lz`` of the box. ``disp`` is the Lees-Edwards shift [length] of the
image displaced by +L_gradient (our ``s_LE``). Lengths [length] are in the file's units (ours:
the mean radius).

Contract
--------
* ``read_lfdem_config(path, max_overlap=0.05) -> dict`` with ``x`` (N, 3) team axes in the box,
  ``a`` (N,), ``box`` (Lx, Ly, Lz) team axes, ``phi`` (header vf), ``np1``, ``np2``, ``vf1``,
  ``vf2``, ``disp``. Raises :class:`UserError` (one line naming file and line) for malformed
  lines, a particle count differing from ``np1 + np2``, non-positive radii or box sizes, a box
  whose volume fraction differs from ``vf`` by more than 0.1 % (relative), and any pair
  overlapping by more than ``max_overlap * (a_i + a_j)``.
* ``write_lfdem_config(path, x, a, box, phi, disp=0.0)``: the inverse (17 significant digits,
  so read(write(c)) == c exactly). ``np1``/``np2`` count the small/large radius when there are
  at most two distinct radii; otherwise ``np1 = N``, ``np2 = 0`` (LF_DEM only uses their sum).
* ``read_radius_file(path) -> ndarray``: radii from a netCDF file (variable ``radius`` on dim
  ``particle``, as written by the psd stage) or a text file (numbers separated by white space
  or commas, ``#`` comments); rejects empty lists and non-positive or non-finite radii.
"""

from __future__ import annotations

import math
import os

import numpy as np

from ..errors import UserError
from ..psd.moments import solid_volume
from .box import pair_separations, wrap_positions
from .neighbours import cell_list_pairs

HEADER = "# np1 np2 vf lx ly lz vf1 vf2 disp"
PHI_RTOL = 1e-3


def max_pair_overlap(x, a, box, s_le=0.0):
    """Largest ``(a_i + a_j - r) / (a_i + a_j)`` over all pairs and the pair ``(i, j)``.

    Returns ``(0.0, -1, -1)`` when nothing overlaps. Uses the Lees-Edwards cell list.
    """
    x = np.ascontiguousarray(x, dtype=np.float64)
    a = np.ascontiguousarray(a, dtype=np.float64)
    Lx, Ly, Lz = (float(v) for v in box)
    if a.size < 2:
        return 0.0, -1, -1
    pi, pj = cell_list_pairs(x, a, Lx, Ly, Lz, float(s_le), 0.0, 0.0)
    if pi.size == 0:
        return 0.0, -1, -1
    d, _k = pair_separations(x, pi, pj, Lx, Ly, Lz, float(s_le))
    s = a[pi] + a[pj]
    rel = (s - np.sqrt(np.sum(d * d, axis=1))) / s
    p = int(np.argmax(rel))
    return float(rel[p]), int(pi[p]), int(pj[p])


def _numbers(text: str, path, lineno: int, what: str) -> list[float]:
    try:
        return [float(v) for v in text.split()]
    except ValueError:
        raise UserError(
            f"{path}, line {lineno}: cannot read {what} from {text.strip()!r}; "
            "expected numbers separated by spaces."
        ) from None


def read_lfdem_config(path, max_overlap: float = 0.05) -> dict:
    """Read an LF_DEM configuration file into team axes (see the module docstring)."""
    path = os.fspath(path)
    try:
        with open(path, encoding="utf-8") as fh:
            lines = fh.read().splitlines()
    except FileNotFoundError:
        raise UserError(f"configuration file {path} does not exist.") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"cannot read configuration file {path}: {exc}.") from None
    comments = [(n, ln) for n, ln in enumerate(lines, 1) if ln.lstrip().startswith("#")]
    header = None
    for n, ln in comments:  # the first comment line made only of numbers holds the values
        body = ln.lstrip()[1:]
        try:
            vals = [float(v) for v in body.split()]
        except ValueError:
            continue
        if vals:
            header = (n, vals)
            break
    if header is None:
        raise UserError(
            f"{path}: no LF_DEM header found; the file must start with '{HEADER}' and a "
            "comment line holding these values."
        )
    hn, hv = header
    if len(hv) < 6:
        raise UserError(
            f"{path}, line {hn}: the header needs at least 'np1 np2 vf lx ly lz', got "
            f"{len(hv)} numbers."
        )
    hv = hv + [0.0] * (9 - len(hv))
    np1, np2, vf, lx, ly, lz, vf1, vf2, disp = hv[:9]
    if (not (math.isfinite(np1) and math.isfinite(np2)) or np1 != int(np1) or np2 != int(np2)
            or np1 < 0 or np2 < 0):
        raise UserError(f"{path}, line {hn}: np1 and np2 must be non-negative integers.")
    if min(lx, ly, lz) <= 0 or not all(map(math.isfinite, (lx, ly, lz))):
        raise UserError(f"{path}, line {hn}: box sizes lx ly lz must be positive.")
    if not (0.0 < vf < 1.0):
        raise UserError(f"{path}, line {hn}: volume fraction vf={vf:g} must lie in (0, 1).")
    rows = []
    for n, ln in enumerate(lines, 1):
        if not ln.strip() or ln.lstrip().startswith("#"):
            continue
        vals = _numbers(ln, path, n, "'x y z a'")
        if len(vals) != 4:
            raise UserError(f"{path}, line {n}: expected 4 numbers 'x y z a', found {len(vals)}.")
        if not all(map(math.isfinite, vals)):
            raise UserError(f"{path}, line {n}: positions and radius must be finite numbers.")
        if vals[3] <= 0:
            raise UserError(f"{path}, line {n}: radius {vals[3]:g} is not positive.")
        rows.append(vals)
    n_expect = int(np1) + int(np2)
    if len(rows) != n_expect:
        raise UserError(
            f"{path}: the header announces np1+np2={n_expect} particles but the file has "
            f"{len(rows)} particle lines."
        )
    data = np.array(rows, dtype=np.float64).reshape(-1, 4)
    a = data[:, 3].copy()
    # LF_DEM (x, y=vorticity, z=gradient) -> team (x, y=gradient, z=vorticity)
    x = np.ascontiguousarray(data[:, [0, 2, 1]])
    box = (float(lx), float(lz), float(ly))
    phi_box = solid_volume(a) / (box[0] * box[1] * box[2])
    if abs(phi_box - vf) > PHI_RTOL * vf:
        raise UserError(
            f"{path}: the radii fill phi={phi_box:.6g} of the box {lx:g} x {ly:g} x {lz:g}, "
            f"but the header says vf={vf:g}; fix the box sizes or vf."
        )
    wrap_positions(x, box[0], box[1], box[2], float(disp) % box[0])
    worst, i, j = max_pair_overlap(x, a, box, float(disp) % box[0])
    if worst > max_overlap:
        raise UserError(
            f"{path}: particles {i} and {j} (0-based) overlap by {100 * worst:.3g}% of "
            f"a_i+a_j (allowed {100 * max_overlap:g}%); relax the configuration first."
        )
    return {
        "x": x,
        "a": a,
        "box": box,
        "phi": float(vf),
        "np1": int(np1),
        "np2": int(np2),
        "vf1": float(vf1),
        "vf2": float(vf2),
        "disp": float(disp),
    }


def write_lfdem_config(path, x, a, box, phi, disp: float = 0.0) -> None:
    """Write team-axes positions ``x`` (N, 3), radii ``a`` and ``box`` in LF_DEM's format."""
    x = np.asarray(x, dtype=np.float64)
    a = np.asarray(a, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] != 3 or a.shape != (x.shape[0],):
        raise UserError("write_lfdem_config needs positions (N, 3) and radii (N,).")
    if not np.all(a > 0):
        raise UserError("write_lfdem_config: all radii must be positive.")
    Lx, Ly, Lz = (float(v) for v in box)
    phi_box = solid_volume(a) / (Lx * Ly * Lz)
    if abs(phi_box - phi) > PHI_RTOL * phi:
        raise UserError(
            f"write_lfdem_config: the radii fill phi={phi_box:.6g} of the box, not phi={phi:g}."
        )
    radii = np.unique(a)
    if radii.size <= 2:
        small = a == radii[0]
        np1, np2 = int(small.sum()), int((~small).sum())
        vf1 = solid_volume(a[small]) / (Lx * Ly * Lz)
        vf2 = solid_volume(a[~small]) / (Lx * Ly * Lz)
    else:
        np1, np2, vf1, vf2 = a.size, 0, phi_box, 0.0
    g = "{:.17g}".format
    out = [
        HEADER,
        "# " + " ".join([str(np1), str(np2), g(phi), g(Lx), g(Lz), g(Ly), g(vf1), g(vf2), g(disp)]),
    ]
    # team (x, y=gradient, z=vorticity) -> LF_DEM (x, y=vorticity, z=gradient)
    for (px, py, pz), r in zip(x, a, strict=True):
        out.append(f"{g(px)} {g(pz)} {g(py)} {g(r)}")
    tmp = f"{os.fspath(path)}.tmp{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write("\n".join(out) + "\n")
    os.replace(tmp, path)


def read_radius_file(path) -> np.ndarray:
    """Radii [length] from a netCDF file (variable ``radius``) or a plain text list."""
    path = os.fspath(path)
    if not os.path.exists(path):
        raise UserError(f"radius file {path} does not exist.")
    with open(path, "rb") as fh:
        magic = fh.read(4)
    if magic[:3] == b"CDF" or magic == b"\x89HDF":
        from ..files import read_netcdf

        ds = read_netcdf(path, "radius file", variables=("radius",))
        r = np.asarray(ds["radius"].values, dtype=np.float64).ravel()
        r = r[~np.isnan(r)]  # NaN padding, if any
    else:
        vals = []
        try:
            with open(path, encoding="utf-8") as fh:
                for n, ln in enumerate(fh, 1):
                    body = ln.split("#", 1)[0].replace(",", " ")
                    if body.strip():
                        vals.extend(_numbers(body, path, n, "radii"))
        except UnicodeDecodeError:
            raise UserError(f"{path} is neither a netCDF file nor a text list of radii.") from None
        r = np.array(vals, dtype=np.float64)
    if r.size == 0:
        raise UserError(f"{path} contains no radii.")
    bad = np.flatnonzero(~np.isfinite(r) | (r <= 0))
    if bad.size:
        raise UserError(
            f"{path}: radius number {bad[0] + 1} is {r[bad[0]]:g}; all radii must be positive."
        )
    return r
