"""Cubic periodic box with Lees-Edwards boundary conditions (docs/model.md §2).

Team axes: x flow, y velocity gradient, z vorticity; ``U_inf = gammadot * y * e_x``.
All lengths [length] are in units of the number-mean radius; strain is dimensionless.

Contract
--------
* ``le_offset(strain, Lx, Ly)`` -> ``s_LE = (strain * Ly) mod Lx`` in ``[0, Lx)`` (2.2).
* ``min_image(dx, dy, dz, Lx, Ly, Lz, s_le)`` (numba) -> ``(dx, dy, dz, k)``: the minimum-image
  separation ``r_ij = x_j - x_i`` and the image index ``k`` in {-1, 0, +1} of ``j`` across the y
  boundary (2.3). The image of ``j`` moves with ``U_j + k * gammadot * Ly * e_x``, so the relative
  velocity is ``V_j - V_i + gammadot * dy * e_x`` with the returned ``dy``.
* ``wrap_positions(x, Lx, Ly, Lz, s_le)`` (numba, in place on an (N, 3) array) -> the wrapping
  rule of 2.2: crossing y by +Ly shifts x by -s_LE; then x, z are taken modulo the box.
* ``pair_separations(x, pi, pj, Lx, Ly, Lz, s_le)`` (numba) -> ``(d (M, 3), k (M,))``, the
  minimum image of every listed pair.
* ``box_length(radii, phi)`` -> the side L of the cubic box holding ``radii`` at volume
  fraction ``phi`` (2.1).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..errors import UserError
from ..psd.moments import solid_volume


def le_offset(strain: float, Lx: float, Ly: float) -> float:
    """Lees-Edwards offset ``s_LE = (strain * Ly) mod Lx`` in ``[0, Lx)`` [length]."""
    s = math.fmod(float(strain) * float(Ly), float(Lx))
    if s < 0.0:
        s += Lx
    if s >= Lx:  # fmod of a tiny negative number plus Lx can round to Lx
        s = 0.0
    return s


@njit(cache=True)
def min_image(dx, dy, dz, Lx, Ly, Lz, s_le):
    """Minimum-image separation across the sheared box (docs/model.md §2.3).

    ``(dx, dy, dz)`` = ``x_j - x_i`` in primary-box coordinates [length]; returns the wrapped
    separation and the y-image index ``k`` of ``j`` (-1, 0 or +1).
    """
    k = 0
    if dy > 0.5 * Ly:
        dy -= Ly
        dx -= s_le
        k = -1
    elif dy < -0.5 * Ly:
        dy += Ly
        dx += s_le
        k = 1
    dx -= Lx * np.floor(dx / Lx + 0.5)
    dz -= Lz * np.floor(dz / Lz + 0.5)
    return dx, dy, dz, k


@njit(cache=True)
def wrap_positions(x, Lx, Ly, Lz, s_le):
    """Bring every position of the (N, 3) array ``x`` back into ``[0,Lx)x[0,Ly)x[0,Lz)`` in place.

    Crossing the top (y >= Ly) moves the particle to the bottom image, shifted by ``-s_LE`` in x;
    crossing the bottom shifts it by ``+s_LE`` (docs/model.md §2.2). Velocities are not touched: store
    non-affine velocities, which are continuous across the boundary.
    """
    n = x.shape[0]
    for i in range(n):
        y = x[i, 1]
        if y >= Ly or y < 0.0:
            m = np.floor(y / Ly)
            y -= m * Ly
            x[i, 0] -= m * s_le
            if y >= Ly:
                y -= Ly
            y = max(y, 0.0)
            x[i, 1] = y
        x[i, 0] = _wrap1(x[i, 0], Lx)
        x[i, 2] = _wrap1(x[i, 2], Lz)


@njit(cache=True)
def _wrap1(v, L):
    """``v mod L`` in ``[0, L)``, guarding against ``-tiny + L`` rounding to ``L``."""
    if v >= L or v < 0.0:
        v -= L * np.floor(v / L)
        if v >= L:
            v = 0.0
    return v


def box_length(radii, phi: float) -> float:
    """Side L [length] of the cubic box with volume ``sum(4/3 pi a^3) / phi`` (docs/model.md §2.1;
    the solid volume is :func:`polysusp.psd.moments.solid_volume`, as everywhere else)."""
    a = np.asarray(radii, dtype=np.float64)
    if a.ndim != 1 or a.size == 0:
        raise UserError("box_length needs a non-empty one-dimensional array of radii.")
    if not np.all(a > 0) or not np.all(np.isfinite(a)):
        raise UserError("all particle radii must be positive and finite.")
    if not (0.0 < phi < 1.0):
        raise UserError(f"volume fraction phi={phi} must lie strictly between 0 and 1.")
    volume = solid_volume(a) / phi
    return volume ** (1.0 / 3.0)


@njit(cache=True)
def pair_separations(x, pi, pj, Lx, Ly, Lz, s_le):
    """Minimum-image ``r_ij = x_j - x_i`` (M, 3) [length] and image index k (M,) of each pair."""
    m = pi.shape[0]
    d = np.empty((m, 3))
    k = np.empty(m, dtype=np.int64)
    for p in range(m):
        i = pi[p]
        j = pj[p]
        dx, dy, dz, kk = min_image(
            x[j, 0] - x[i, 0], x[j, 1] - x[i, 1], x[j, 2] - x[i, 2], Lx, Ly, Lz, s_le
        )
        d[p, 0] = dx
        d[p, 1] = dy
        d[p, 2] = dz
        k[p] = kk
    return d, k
