"""Frictional contacts: tangential stretch, Coulomb law, spring forces (docs/model.md §4).

Contact state lives on the pair list: ``in_contact[p]`` (uint8) and the tangential stretch
``xi[p]`` (3,) [length]. A contact exists while h <= 0; it is created with zero stretch and
deleted (stretch lost) when h > 0. Spring forces on i: normal ``-kn abar delta n``, tangential
``+kt abar xi`` (i is dragged along j's motion); forces in 6 pi eta0 a_ref^2 gammadot.
"""

from __future__ import annotations

import math

from numba import njit

from .geometry import CONTACT

OMEGA_INF_Z = -0.5  # Omega_inf = -gammadot/2 e_z (docs/model.md §0)


@njit(cache=True, inline="always")
def spring_magnitudes(xi, gap, p, abar, kn, kt):
    """(normal spring force kn abar delta, tangential spring force kt abar |xi|) of pair p,
    delta = -gap its overlap (docs/model.md §4.2-4.3)."""
    fn = kn * abar * (-gap[p])
    ft = kt * abar * math.sqrt(xi[p, 0] ** 2 + xi[p, 1] ** 2 + xi[p, 2] ** 2)
    return fn, ft


@njit(cache=True)
def increment_stretch(xi, xi0, in_contact, pi, pj, a, nvec, dvec, V, W, dt):
    """xi = xi0 + dt * v_slip for every pair in contact (docs/model.md §4.4, step 1).

    v_slip = P [V_j - V_i + gammadot d_y e_x - (a_i Omega_i + a_j Omega_j) x n] with the
    geometry (n, d) of the configuration the velocities belong to; V, W (N,3) non-affine.
    Returns the largest |v_slip| [a_ref gammadot].
    """
    vmax = 0.0
    for p in range(pi.shape[0]):
        if in_contact[p] == 0:
            continue
        i = pi[p]
        j = pj[p]
        nx, ny, nz = nvec[p, 0], nvec[p, 1], nvec[p, 2]
        ux = V[j, 0] - V[i, 0] + dvec[p, 1]
        uy = V[j, 1] - V[i, 1]
        uz = V[j, 2] - V[i, 2]
        ox = a[i] * W[i, 0] + a[j] * W[j, 0]
        oy = a[i] * W[i, 1] + a[j] * W[j, 1]
        oz = a[i] * (W[i, 2] + OMEGA_INF_Z) + a[j] * (W[j, 2] + OMEGA_INF_Z)
        # (a_i Omega_i + a_j Omega_j) x n
        cx = oy * nz - oz * ny
        cy = oz * nx - ox * nz
        cz = ox * ny - oy * nx
        vx = ux - cx
        vy = uy - cy
        vz = uz - cz
        vn = vx * nx + vy * ny + vz * nz
        vx -= vn * nx
        vy -= vn * ny
        vz -= vn * nz
        xi[p, 0] = xi0[p, 0] + dt * vx
        xi[p, 1] = xi0[p, 1] + dt * vy
        xi[p, 2] = xi0[p, 2] + dt * vz
        v = math.sqrt(vx * vx + vy * vy + vz * vz)
        vmax = max(vmax, v)
    return vmax


@njit(cache=True)
def update_contacts(xi, in_contact, kind, nvec, gap, a, pi, pj, kn, kt, mu):
    """Create / delete contacts from the current geometry, project the stretch onto the
    tangent plane and apply the Coulomb law (docs/model.md §4.1, 4.3, 4.4 steps 2-3).

    Returns (number of contacts, number sliding).
    """
    n_contact = 0
    n_slide = 0
    for p in range(pi.shape[0]):
        if kind[p] != CONTACT:
            if in_contact[p] != 0:
                in_contact[p] = 0
            xi[p, 0] = 0.0
            xi[p, 1] = 0.0
            xi[p, 2] = 0.0
            continue
        n_contact += 1
        if in_contact[p] == 0 or mu == 0.0:
            in_contact[p] = 1
            xi[p, 0] = 0.0
            xi[p, 1] = 0.0
            xi[p, 2] = 0.0
            continue
        nx, ny, nz = nvec[p, 0], nvec[p, 1], nvec[p, 2]
        t = xi[p, 0] * nx + xi[p, 1] * ny + xi[p, 2] * nz
        xi[p, 0] -= t * nx
        xi[p, 1] -= t * ny
        xi[p, 2] -= t * nz
        fn, ft = spring_magnitudes(xi, gap, p, 0.5 * (a[pi[p]] + a[pj[p]]), kn, kt)
        limit = mu * fn
        if ft > limit:
            scale = limit / ft if ft > 0.0 else 0.0
            xi[p, 0] *= scale
            xi[p, 1] *= scale
            xi[p, 2] *= scale
            n_slide += 1
    return n_contact, n_slide
