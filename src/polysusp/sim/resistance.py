"""Assembly of the 6N x 6N resistance matrix R_FU and the right-hand side (docs/model.md §3.5-3.11, 5.2).

Block-sparse storage: ``D`` (N,6,6) explicit diagonal blocks (one-body drag + the ii/jj
blocks of all pairs of a particle) and, matrix-free, ``C`` (M,8) the eight numbers that fix
the off-diagonal block of pair p = (i, j): (X, Y, b_i, b_j, c_ij, n_x, n_y, n_z); the block
(rows i, columns j) is [[-A, b_j K], [b_i K, c_ij P]] with A = X nn + Y P, K = [n]_x, and
block (j, i) is its transpose (docs/model.md §3.5). 64 bytes per pair instead of 288: the
matrix-vector product streams a quarter of the memory. Only pairs listed in
``active[:n_active]`` carry a block. DOF order per particle (V_x, V_y, V_z, W_x, W_y, W_z), non-affine velocities.

RHS ``b`` (N,6) = strain forcing R_FE:E of lubricated pairs + contact springs + affine part
of the contact dashpot (LF_DEM's form: its torque acts at the contact point, docs/model.md §3.11).
Units: resistances / (6 pi eta0), forces in 6 pi eta0 a_ref^2 gammadot, gammadot = 1.
"""

from __future__ import annotations

from numba import njit

from .contact import spring_magnitudes
from .geometry import CONTACT, LUB
from .lubrication import gap_factors, resistance_coefficients


@njit(cache=True, inline="always")
def _add_pair_blocks(D, C, p, i, j, nx, ny, nz, X, Y, bi, bj, cii, cij, cjj):
    """Add the pair's 12x12 block (docs/model.md §3.5) into D[i], D[j]; store its coefficients in C[p]."""
    n = (nx, ny, nz)
    for r in range(3):
        for c in range(3):
            nn = n[r] * n[c]
            pp = (1.0 if r == c else 0.0) - nn
            A = X * nn + Y * pp
            # K[r, c] = [n]_x
            if r == c:
                K = 0.0
            elif r == 0 and c == 1:
                K = -nz
            elif r == 0 and c == 2:
                K = ny
            elif r == 1 and c == 0:
                K = nz
            elif r == 1 and c == 2:
                K = -nx
            elif r == 2 and c == 0:
                K = -ny
            else:
                K = nx
            D[i, r, c] += A
            D[i, r, c + 3] += bi * K
            D[i, r + 3, c] -= bi * K
            D[i, r + 3, c + 3] += cii * pp
            D[j, r, c] += A
            D[j, r, c + 3] -= bj * K
            D[j, r + 3, c] += bj * K
            D[j, r + 3, c + 3] += cjj * pp
    C[p, 0] = X
    C[p, 1] = Y
    C[p, 2] = bi
    C[p, 3] = bj
    C[p, 4] = cij
    C[p, 5] = nx
    C[p, 6] = ny
    C[p, 7] = nz


@njit(cache=True, inline="always")
def _add_pair_load(b, i, j, fx, fy, fz, tx, ty, tz, ci, cj):
    """b: force +f on i, -f on j; torques ci*t on i and cj*t on j."""
    b[i, 0] += fx
    b[i, 1] += fy
    b[i, 2] += fz
    b[j, 0] -= fx
    b[j, 1] -= fy
    b[j, 2] -= fz
    b[i, 3] += ci * tx
    b[i, 4] += ci * ty
    b[i, 5] += ci * tz
    b[j, 3] += cj * tx
    b[j, 4] += cj * ty
    b[j, 5] += cj * tz


@njit(cache=True)
def assemble(a, pi, pj, kind, nvec, dvec, gap, xi, roughness, tangential, sd_coeff,
             beta_n, beta_t, kn, kt, D, C, b, active, h_spring=0.0, mu=0.0):
    """Fill D, C, b and the active-pair list in place; return the number of active pairs.

    ``h_spring`` > 0 [strain] treats the tangential springs of sticking contacts (|F_t| below
    mu F_n) linearly implicitly over a step of that length: each such contact gets the
    resistance h kt abar |P u|^2 of its contact-point slip u = V_j - V_i + a_i n x W_i +
    a_j n x W_j; the affine dashpot forcing below, written with the same coefficients, then
    carries h kt abar P u_inf, the spring force gained from the affine slip over the step. 0
    gives the plain R_FU of docs/model.md §5.2.
    """
    N = a.shape[0]
    for i in range(N):
        for r in range(6):
            b[i, r] = 0.0
            for c in range(6):
                D[i, r, c] = 0.0
        ai = a[i]
        t = sd_coeff * ai
        rr = sd_coeff * (4.0 / 3.0) * ai * ai * ai
        D[i, 0, 0] = t
        D[i, 1, 1] = t
        D[i, 2, 2] = t
        D[i, 3, 3] = rr
        D[i, 4, 4] = rr
        D[i, 5, 5] = rr
    n_active = 0
    for p in range(pi.shape[0]):
        kd = kind[p]
        if kd != LUB and kd != CONTACT:
            continue
        i = pi[p]
        j = pj[p]
        ai = a[i]
        aj = a[j]
        s = ai + aj
        nx, ny, nz = nvec[p, 0], nvec[p, 1], nvec[p, 2]
        if kd == LUB:
            lam_x, lam_y = gap_factors(2.0 * gap[p] / s, roughness, tangential)
        else:
            lam_x, lam_y = beta_n, beta_t
        X, Y, bi, bj, cii, cij, cjj = resistance_coefficients(ai, aj, lam_x, lam_y)
        k_imp = 0.0
        if kd == CONTACT and h_spring > 0.0 and mu > 0.0:
            fn, ft = spring_magnitudes(xi, gap, p, 0.5 * s, kn, kt)
            if ft < mu * fn * (1.0 - 1e-9):  # sticking: below the Coulomb limit
                k_imp = h_spring * kt * 0.5 * s
                Y += k_imp
                bi -= k_imp * ai
                bj -= k_imp * aj
                cii += k_imp * ai * ai
                cij += k_imp * ai * aj
                cjj += k_imp * aj * aj
        _add_pair_blocks(D, C, p, i, j, nx, ny, nz, X, Y, bi, bj, cii, cij, cjj)
        active[n_active] = p
        n_active += 1
        if kd == LUB:
            # strain forcing (3.6): F_i = s A E n, T_i = -s b_i n x En, E n = (n_y, n_x, 0)/2
            ex = 0.5 * ny
            ey = 0.5 * nx
            nen = nx * ex + ny * ey
            fx = s * (X * nen * nx + Y * (ex - nen * nx))
            fy = s * (X * nen * ny + Y * (ey - nen * ny))
            fz = s * (X * nen * nz + Y * (0.0 - nen * nz))
            cx = ny * 0.0 - nz * ey
            cy = nz * ex - nx * 0.0
            cz = nx * ey - ny * ex
            _add_pair_load(b, i, j, fx, fy, fz, cx, cy, cz, -s * bi, -s * bj)
        else:
            # affine dashpot forcing (3.11): F = A (d_y e_x) - (b_i + b_j) n x Omega_inf
            dy = dvec[p, 1]
            fx = (X * nx * nx + Y * (1.0 - nx * nx)) * dy
            fy = (X - Y) * ny * nx * dy
            fz = (X - Y) * nz * nx * dy
            bb = bi + bj
            # n x Omega_inf with Omega_inf = (0, 0, -1/2): (-n_y/2, n_x/2, 0)
            fx -= bb * (-0.5 * ny)
            fy -= bb * (0.5 * nx)
            # springs (4.2, 4.3)
            abar = 0.5 * s
            fn = kn * abar * (-gap[p])
            tx = kt * abar * xi[p, 0]
            ty = kt * abar * xi[p, 1]
            tz = kt * abar * xi[p, 2]
            fx += -fn * nx + tx
            fy += -fn * ny + ty
            fz += -fn * nz + tz
            # torques at the contact point: a_i n x (F_dp + F_t); the normal spring has none
            gx = fx + fn * nx
            gy = fy + fn * ny
            gz = fz + fn * nz
            qx = ny * gz - nz * gy
            qy = nz * gx - nx * gz
            qz = nx * gy - ny * gx
            _add_pair_load(b, i, j, fx, fy, fz, qx, qy, qz, ai, aj)
    return n_active
