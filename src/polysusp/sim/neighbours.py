"""Pair lists for the sheared periodic box: a numba cell list with the Lees-Edwards shift.

Reference: model.md sections 3.2 (lubrication range), 9.1-9.3 (ranges, cell list, rebuild).
Lengths [length] in units of the mean radius, team axes (x flow, y gradient, z vorticity).

Contract
--------
* ``lub_range(ai, aj, xi_max)`` (numba): ``r_lub_ij = a_i + a_j + xi_max * abar_ij`` when
  ``1/2 < a_i/a_j < 2``, else ``a_i + a_j + xi_max * min(a_i, a_j)`` (3.2).
* ``max_lub_range(a, xi_max)``: ``max_{i<j} r_lub_ij`` over all pairs, O(N log N).
* ``candidate_pairs(x, a, box, s_le, skin, lub_max_gap=0.5) -> (pi, pj)``: int64 arrays of every
  pair ``i < j`` with minimum-image distance ``r < r_lub_ij + skin``, sorted by ``(i, j)``.
  Cells of width ``>= max r_lub + skin``; rows touching the y boundary look at the x-cells of
  the opposite row that cover their own x range shifted by ``-/+ s_LE`` (the 4-cell window of
  9.2); a direction with fewer than 3 cells is one cell (x too when y is one cell), and the
  O(N^2) loop is used when all are; the result equals the O(N^2) search exactly.
* ``needs_rebuild(disp_since_build_max, strain_since_build, r_max, skin)``: Verlet criterion of
  9.3, ``gammadot (r_max + skin) dgamma + 2 max_i |int V_i dt| > skin`` (gammadot = 1).
* ``brute_force_pairs(...)``: the O(N^2) reference with the same output (tests, tiny boxes).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .box import min_image


@njit(cache=True)
def lub_range(ai, aj, xi_max):
    """Lubrication cut-off distance ``r_lub_ij`` [length] of a pair (model.md 3.2)."""
    ratio = ai / aj
    if 0.5 < ratio < 2.0:
        return ai + aj + xi_max * 0.5 * (ai + aj)
    return ai + aj + xi_max * min(ai, aj)


def max_lub_range(a, xi_max: float = 0.5) -> float:
    """``max_{i<j} r_lub_ij`` [length] over all pairs of distinct particles, in O(N log N).

    For a fixed smaller radius a_i, r_lub grows with a_j except for a drop where a_j crosses
    2 a_i, so the maximum is at the largest a_j < 2 a_i or at the largest a_j overall.
    """
    s = np.sort(np.asarray(a, dtype=np.float64))
    n = s.size
    if n < 2:
        return 0.0
    best = 0.0
    idx = np.arange(n - 1)
    # partner 1: the largest radius (the last element), for every other particle
    best = max(best, float(np.max(_lub_range_vec(s[:-1], np.full(n - 1, s[-1]), xi_max))))
    # partner 2: the largest a_j < 2 a_i among the particles after i in sorted order
    k = np.searchsorted(s, 2.0 * s[:-1], side="left") - 1
    ok = k > idx
    if np.any(ok):
        best = max(best, float(np.max(_lub_range_vec(s[:-1][ok], s[k[ok]], xi_max))))
    return best


def _lub_range_vec(ai, aj, xi_max):
    ratio = ai / aj
    near = (ratio > 0.5) & (ratio < 2.0)
    return np.where(near, ai + aj + xi_max * 0.5 * (ai + aj), ai + aj + xi_max * np.minimum(ai, aj))


def needs_rebuild(disp_since_build_max, strain_since_build, r_max, skin) -> bool:
    """Verlet-list rebuild test of model.md 9.3 (gammadot = 1, strain = time).

    ``disp_since_build_max`` = ``max_i |int V_i dt|`` [length], the largest non-affine
    displacement since the last build; ``strain_since_build`` the strain accumulated since then;
    ``r_max`` the largest pair range [length]; ``skin`` the list margin [length]. True when a pair
    outside ``r_lub + skin`` at the build could now be inside ``r_lub``.
    """
    affine = (r_max + skin) * abs(strain_since_build)
    return bool(affine + 2.0 * disp_since_build_max > skin)


@njit(cache=True)
def brute_force_pairs(x, a, Lx, Ly, Lz, s_le, xi_max, skin):
    """All pairs i < j with min-image ``r < r_lub_ij + skin`` by the O(N^2) loop."""
    n = x.shape[0]
    buf_i = np.empty(max(16, 8 * n), dtype=np.int64)
    buf_j = np.empty(max(16, 8 * n), dtype=np.int64)
    m = 0
    for i in range(n):
        for j in range(i + 1, n):
            dx, dy, dz, _k = min_image(
                x[j, 0] - x[i, 0], x[j, 1] - x[i, 1], x[j, 2] - x[i, 2], Lx, Ly, Lz, s_le
            )
            rc = lub_range(a[i], a[j], xi_max) + skin
            if dx * dx + dy * dy + dz * dz < rc * rc:
                if m >= buf_i.shape[0]:
                    buf_i = _grow(buf_i, m)
                    buf_j = _grow(buf_j, m)
                buf_i[m] = i
                buf_j[m] = j
                m += 1
    return buf_i[:m].copy(), buf_j[:m].copy()


@njit(cache=True)
def _grow(buf, m):
    out = np.empty(2 * buf.shape[0], dtype=np.int64)
    out[:m] = buf[:m]
    return out


@njit(cache=True)
def _cell_of(v, w, nc):
    c = int(np.floor(v / w))
    c = max(c, 0)
    if c >= nc:
        c = nc - 1
    return c


@njit(cache=True)
def cell_list_pairs(x, a, Lx, Ly, Lz, s_le, xi_max, skin, width):
    """Cell-list search for all pairs i < j with ``r < r_lub_ij + skin``, sorted by (i, j).

    ``width`` [length] >= max_ij r_lub_ij + skin is the minimum cell width. Positions must lie
    in the primary box. Falls back to the O(N^2) loop when no direction has 3 cells.
    """
    n = x.shape[0]
    nx = int(np.floor(Lx / width))
    ny = int(np.floor(Ly / width))
    nz = int(np.floor(Lz / width))
    if nx < 3:
        nx = 1
    if ny < 3:
        ny = 1
    if nz < 3:
        nz = 1
    if ny == 1:
        # one row in y: every pair may also meet through the sheared y image, whose x window
        # is not a cell window of the unshifted row; scan whole x rows
        nx = 1
    if nx == 1 and ny == 1 and nz == 1:
        return brute_force_pairs(x, a, Lx, Ly, Lz, s_le, xi_max, skin)
    wx = Lx / nx
    wy = Ly / ny
    wz = Lz / nz
    ncell = nx * ny * nz
    w2 = width * width
    # counting sort of particles into cells: cell id = (ix * ny + iy) * nz + iz
    cid = np.empty(n, dtype=np.int64)
    cix = np.empty(n, dtype=np.int64)
    ciy = np.empty(n, dtype=np.int64)
    ciz = np.empty(n, dtype=np.int64)
    start = np.zeros(ncell + 1, dtype=np.int64)
    for i in range(n):
        ix = _cell_of(x[i, 0], wx, nx)
        iy = _cell_of(x[i, 1], wy, ny)
        iz = _cell_of(x[i, 2], wz, nz)
        cix[i] = ix
        ciy[i] = iy
        ciz[i] = iz
        c = (ix * ny + iy) * nz + iz
        cid[i] = c
        start[c + 1] += 1
    for c in range(ncell):
        start[c + 1] += start[c]
    fill = start[:-1].copy()
    members = np.empty(n, dtype=np.int64)
    for i in range(n):
        c = cid[i]
        members[fill[c]] = i
        fill[c] += 1
    # positions and radii in cell order, for contiguous reads in the inner loop
    xs = np.empty((n, 3))
    as_ = np.empty(n)
    for p in range(n):
        j = members[p]
        xs[p, 0] = x[j, 0]
        xs[p, 1] = x[j, 1]
        xs[p, 2] = x[j, 2]
        as_[p] = a[j]

    # neighbour offsets per direction (a one-cell direction only has offset 0)
    dzs = np.array([-1, 0, 1]) if nz >= 3 else np.array([0])
    dxs = np.array([-1, 0, 1]) if nx >= 3 else np.array([0])
    dys = np.array([-1, 0, 1]) if ny >= 3 else np.array([0])
    xcells = np.empty(nx, dtype=np.int64)

    cap = max(16, 16 * n)
    buf_i = np.empty(cap, dtype=np.int64)
    buf_j = np.empty(cap, dtype=np.int64)
    m = 0
    row = np.empty(64, dtype=np.int64)
    for i in range(n):
        ix = cix[i]
        iy = ciy[i]
        iz = ciz[i]
        xi0 = x[i, 0]
        xi1 = x[i, 1]
        xi2 = x[i, 2]
        ai = a[i]
        nrow = 0
        for oy in dys:
            jy = iy + oy
            shift = 0.0  # x shift of the image row that holds the neighbours
            if jy >= ny:
                jy -= ny
                shift = s_le  # top row sees the bottom row's +Ly image, displaced by +s_LE
            elif jy < 0:
                jy += ny
                shift = -s_le
            # x cells of row jy to scan
            if shift == 0.0 or nx == 1:
                nxc = dxs.shape[0]
                for q in range(nxc):
                    xcells[q] = (ix + dxs[q]) % nx
            else:
                # image particles must have x in [(ix-1) wx, (ix+2) wx]; before shifting,
                # that is the interval below minus `shift`.
                lo = int(np.floor(((ix - 1) * wx - shift) / wx))
                hi = int(np.floor(((ix + 2) * wx - shift) / wx))
                cnt = hi - lo + 1
                cnt = min(cnt, nx)
                nxc = 0
                for q in range(cnt):
                    xcells[nxc] = (lo + q) % nx
                    nxc += 1
            for q in range(nxc):
                jx = xcells[q]
                for oz in dzs:
                    jz = (iz + oz) % nz
                    c = (jx * ny + jy) * nz + jz
                    for p in range(start[c], start[c + 1]):
                        j = members[p]
                        if j <= i:
                            continue
                        dx, dy, dz, _k = min_image(
                            xs[p, 0] - xi0, xs[p, 1] - xi1, xs[p, 2] - xi2, Lx, Ly, Lz, s_le
                        )
                        r2 = dx * dx + dy * dy + dz * dz
                        if r2 >= w2:
                            continue
                        rc = lub_range(ai, as_[p], xi_max) + skin
                        if r2 < rc * rc:
                            if nrow >= row.shape[0]:
                                row = _grow(row, nrow)
                            row[nrow] = j
                            nrow += 1
        if nrow > 1:
            row[:nrow].sort()
        if m + nrow > buf_i.shape[0]:
            buf_i = _grow(buf_i, m)
            buf_j = _grow(buf_j, m)
        for q in range(nrow):
            buf_i[m] = i
            buf_j[m] = row[q]
            m += 1
    return buf_i[:m].copy(), buf_j[:m].copy()


def candidate_pairs(x, a, box, s_le, skin, lub_max_gap: float = 0.5):
    """Every pair i < j with minimum-image distance ``r < r_lub_ij + skin`` (model.md 9.2).

    ``x`` (N, 3) positions [length] in the primary box, ``a`` (N,) radii [length], ``box`` =
    (Lx, Ly, Lz), ``s_le`` the Lees-Edwards offset [length], ``skin`` [length] >= 0,
    ``lub_max_gap`` = xi_max. Returns int64 arrays ``(pi, pj)`` sorted by (i, j).
    """
    x = np.ascontiguousarray(x, dtype=np.float64)
    a = np.ascontiguousarray(a, dtype=np.float64)
    Lx, Ly, Lz = (float(v) for v in box)
    width = max_lub_range(a, lub_max_gap) + float(skin)
    if width <= 0.0:
        width = max(Lx, Ly, Lz)
    return cell_list_pairs(x, a, Lx, Ly, Lz, float(s_le), float(lub_max_gap), float(skin), width)
