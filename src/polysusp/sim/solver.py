"""Solvers for the block-sparse SPD system R_FU Y = b (docs/model.md §5.2-5.3).

* ``pcg``: conjugate gradients with a 6x6 block-Jacobi preconditioner, in numba, warm-started
  from the previous solution; stops at ||r|| <= tol ||b||.
* ``solve_direct``: scipy sparse LU of the assembled matrix (reference / strict solver).
Storage as in :mod:`polysusp.sim.resistance`: D (N,6,6) explicit diagonal blocks, C (M,8)
matrix-free pair coefficients (X, Y, b_i, b_j, c_ij, n), active pair indices.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numba import njit, prange


@njit(cache=True)
def block_inverses(D, Dinv):
    """Dinv[i] = inverse of the SPD 6x6 block D[i] (Cholesky); returns -1 or the first
    index whose block is not positive definite."""
    L = np.zeros((6, 6))
    Linv = np.zeros((6, 6))
    for i in range(D.shape[0]):
        for r in range(6):
            for c in range(6):
                L[r, c] = 0.0
                Linv[r, c] = 0.0
        for r in range(6):
            for c in range(r + 1):
                s = D[i, r, c]
                for k in range(c):
                    s -= L[r, k] * L[c, k]
                if r == c:
                    if s <= 0.0:
                        return i
                    L[r, r] = math.sqrt(s)
                else:
                    L[r, c] = s / L[c, c]
        for c in range(6):
            Linv[c, c] = 1.0 / L[c, c]
            for r in range(c + 1, 6):
                s = 0.0
                for k in range(c, r):
                    s -= L[r, k] * Linv[k, c]
                Linv[r, c] = s / L[r, r]
        for r in range(6):
            for c in range(6):
                s = 0.0
                for k in range(max(r, c), 6):
                    s += Linv[k, r] * Linv[k, c]
                Dinv[i, r, c] = s
    return -1


@njit(cache=True, inline="always")
def _pair_product(C, p, y, j, b1, b2, acc):
    """acc += block(p) applied to y[j] in matrix-free form (docs/model.md §3.5):
    F = -A V + b1 n x W,  T = b2 n x V + c_ij P W  (rows i: b1 = b_j, b2 = b_i;
    rows j, i.e. the transposed block: b1 = -b_i, b2 = -b_j)."""
    X, Y, cij = C[p, 0], C[p, 1], C[p, 4]
    nx, ny, nz = C[p, 5], C[p, 6], C[p, 7]
    vx, vy, vz = y[j, 0], y[j, 1], y[j, 2]
    wx, wy, wz = y[j, 3], y[j, 4], y[j, 5]
    nv = nx * vx + ny * vy + nz * vz
    nw = nx * wx + ny * wy + nz * wz
    xy = (X - Y) * nv
    acc[0] += -(xy * nx + Y * vx) + b1 * (ny * wz - nz * wy)
    acc[1] += -(xy * ny + Y * vy) + b1 * (nz * wx - nx * wz)
    acc[2] += -(xy * nz + Y * vz) + b1 * (nx * wy - ny * wx)
    acc[3] += b2 * (ny * vz - nz * vy) + cij * (wx - nw * nx)
    acc[4] += b2 * (nz * vx - nx * vz) + cij * (wy - nw * ny)
    acc[5] += b2 * (nx * vy - ny * vx) + cij * (wz - nw * nz)


@njit(cache=True)
def _scatter_pairs(C, pi, pj, active, lo, hi, y, out):
    """out += the off-diagonal products of active pairs lo..hi-1, both directions."""
    acc_i = np.zeros(6)
    acc_j = np.zeros(6)
    for q in range(lo, hi):
        p = active[q]
        i = pi[p]
        j = pj[p]
        for r in range(6):
            acc_i[r] = 0.0
            acc_j[r] = 0.0
        _pair_product(C, p, y, j, C[p, 3], C[p, 2], acc_i)
        _pair_product(C, p, y, i, -C[p, 2], -C[p, 3], acc_j)
        for r in range(6):
            out[i, r] += acc_i[r]
            out[j, r] += acc_j[r]


@njit(cache=True)
def matvec(D, C, pi, pj, active, n_active, y, out):
    """out = R y (serial: diagonal blocks, then each active pair once, both directions)."""
    N = D.shape[0]
    for i in range(N):
        for r in range(6):
            s = 0.0
            for c in range(6):
                s += D[i, r, c] * y[i, c]
            out[i, r] = s
    _scatter_pairs(C, pi, pj, active, 0, n_active, y, out)


@njit(cache=True, parallel=True)
def matvec_parallel(D, C, pi, pj, active, n_active, y, out, buf):
    """out = R y over numba threads: the active pairs are split into one chunk per slice of
    ``buf`` (T, N, 6); each thread scatters its chunk into its own slice, then the rows
    (diagonal block + the T partial sums) are formed in parallel. Same flops as :func:`matvec`.
    """
    T = buf.shape[0]
    chunk = (n_active + T - 1) // T
    for t in prange(T):
        part = buf[t]
        part[:, :] = 0.0
        _scatter_pairs(C, pi, pj, active, t * chunk, min((t + 1) * chunk, n_active), y, part)
    for i in prange(D.shape[0]):
        for r in range(6):
            s = 0.0
            for c in range(6):
                s += D[i, r, c] * y[i, c]
            for t in range(T):
                s += buf[t, i, r]
            out[i, r] = s


@njit(cache=True, parallel=True)
def _dot_parallel(u, v):
    s = 0.0
    for i in prange(u.shape[0]):
        for a in range(6):
            s += u[i, a] * v[i, a]
    return s


@njit(cache=True, parallel=True)
def _precondition_parallel(Dinv, r, z):
    """z = Dinv r; return r.z (threads)."""
    rz = 0.0
    for i in prange(Dinv.shape[0]):
        for a in range(6):
            s = 0.0
            for c in range(6):
                s += Dinv[i, a, c] * r[i, c]
            z[i, a] = s
            rz += r[i, a] * s
    return rz


@njit(cache=True, parallel=True)
def _update_precondition_parallel(y, p, r, q, alpha, Dinv, z):
    """y += alpha p; r -= alpha q; z = Dinv r; return (|r|^2, r.z) in one pass (threads)."""
    rr = 0.0
    rz = 0.0
    for i in prange(y.shape[0]):
        for a in range(6):
            y[i, a] += alpha * p[i, a]
            r[i, a] -= alpha * q[i, a]
            rr += r[i, a] * r[i, a]
        for a in range(6):
            s = 0.0
            for c in range(6):
                s += Dinv[i, a, c] * r[i, c]
            z[i, a] = s
            rz += r[i, a] * s
    return rr, rz


@njit(cache=True, parallel=True)
def _direction_parallel(p, z, beta):
    """p = z + beta p (threads)."""
    for i in prange(p.shape[0]):
        for a in range(6):
            p[i, a] = z[i, a] + beta * p[i, a]


@njit(cache=True)
def _precondition(Dinv, r, z):
    for i in range(Dinv.shape[0]):
        for a in range(6):
            s = 0.0
            for c in range(6):
                s += Dinv[i, a, c] * r[i, c]
            z[i, a] = s


@njit(cache=True)
def _dot(u, v):
    s = 0.0
    for i in range(u.shape[0]):
        for a in range(6):
            s += u[i, a] * v[i, a]
    return s


@njit(cache=True)
def _update(y, p, r, q, alpha):
    """y += alpha p; r -= alpha q; return |r|^2."""
    rr = 0.0
    for i in range(y.shape[0]):
        for a in range(6):
            y[i, a] += alpha * p[i, a]
            r[i, a] -= alpha * q[i, a]
            rr += r[i, a] * r[i, a]
    return rr


@njit(cache=True)
def _direction(p, z, beta):
    """p = z + beta p."""
    for i in range(p.shape[0]):
        for a in range(6):
            p[i, a] = z[i, a] + beta * p[i, a]


@njit(cache=True)
def _apply(D, C, pi, pj, active, n_active, y, out, buf):
    if buf.shape[0] > 1:
        matvec_parallel(D, C, pi, pj, active, n_active, y, out, buf)
    else:
        matvec(D, C, pi, pj, active, n_active, y, out)


#: relative residual at which the warm-start reduction rule of the CG solvers stops asking
#: for more (a solve to this residual counts as exact)
RESIDUAL_FLOOR = 1e-10


@njit(cache=True)
def _stopping_tol(tol, reduction, rnorm, bnorm):
    """Relative residual a CG solve stops at: ``tol``, or ``reduction`` times the relative
    residual of the initial guess if that is smaller (so that a warm start is always improved
    and the solution does not lag behind a slowly changing system), but never below
    min(tol, RESIDUAL_FLOOR). reduction = 1 is the plain rule ||r|| <= tol ||b||."""
    return max(min(tol, reduction * rnorm / bnorm), min(tol, RESIDUAL_FLOOR))


@njit(cache=True)
def pcg(D, C, pi, pj, active, n_active, buf, Dinv, b, y, tol, maxiter, r, z, p, q,
        reduction=1.0):
    """Block-Jacobi preconditioned CG; y holds the initial guess and receives the solution.

    Stops at ||b - A y|| <= t ||b||, t = :func:`_stopping_tol` (tol, reduction).

    ``buf`` (T, N, 6): T > 1 runs the work on numba threads with fused kernels (four parallel
    regions per iteration); a (1, N, 6) buffer selects the serial kernels. Returns
    (iterations, relative residual); iterations = -1 if not converged in maxiter.
    """
    par = buf.shape[0] > 1
    bnorm = math.sqrt(_dot_parallel(b, b) if par else _dot(b, b))
    if bnorm == 0.0:
        y[:, :] = 0.0
        return 0, 0.0
    _apply(D, C, pi, pj, active, n_active, y, q, buf)
    for i in range(y.shape[0]):
        for a in range(6):
            r[i, a] = b[i, a] - q[i, a]
    rnorm = math.sqrt(_dot(r, r))
    tol = _stopping_tol(tol, reduction, rnorm, bnorm)
    if rnorm <= tol * bnorm:
        return 0, rnorm / bnorm
    if par:
        rz = _precondition_parallel(Dinv, r, z)
    else:
        _precondition(Dinv, r, z)
        rz = _dot(r, z)
    p[:, :] = z
    for it in range(1, maxiter + 1):
        _apply(D, C, pi, pj, active, n_active, p, q, buf)
        pq = _dot_parallel(p, q) if par else _dot(p, q)
        if pq <= 0.0:
            return -1, rnorm / bnorm
        alpha = rz / pq
        if par:
            rr, rz_new = _update_precondition_parallel(y, p, r, q, alpha, Dinv, z)
            rnorm = math.sqrt(rr)
            if rnorm <= tol * bnorm:
                return it, rnorm / bnorm
            _direction_parallel(p, z, rz_new / rz)
        else:
            rnorm = math.sqrt(_update(y, p, r, q, alpha))
            if rnorm <= tol * bnorm:
                return it, rnorm / bnorm
            _precondition(Dinv, r, z)
            rz_new = _dot(r, z)
            _direction(p, z, rz_new / rz)
        rz = rz_new
    return -1, rnorm / bnorm


def pair_blocks(C) -> np.ndarray:
    """Explicit (M, 6, 6) off-diagonal blocks [[-A, b_j K], [b_i K, c_ij P]] from C (M, 8)."""
    X, Y, bi, bj, cij = (C[:, k, None, None] for k in range(5))
    n = C[:, 5:8]
    nn = n[:, :, None] * n[:, None, :]
    P = np.eye(3)[None] - nn
    K = np.zeros((len(C), 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -n[:, 2], n[:, 1], -n[:, 0]
    K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = n[:, 2], -n[:, 1], n[:, 0]
    top = np.concatenate([-(X * nn + Y * P), bj * K], axis=2)
    bottom = np.concatenate([bi * K, cij * P], axis=2)
    return np.concatenate([top, bottom], axis=1)


def to_sparse(D, C, pi, pj, active, n_active) -> sp.csc_matrix:
    """The full symmetric 6N x 6N matrix as scipy CSC (for the direct solver and tests)."""
    N = D.shape[0]
    act = np.asarray(active[:n_active])
    O = pair_blocks(np.asarray(C)[act])
    bi = np.concatenate([np.arange(N), pi[act], pj[act]])
    bj = np.concatenate([np.arange(N), pj[act], pi[act]])
    blocks = np.concatenate([D, O, np.transpose(O, (0, 2, 1))], axis=0)
    rr, cc = np.meshgrid(np.arange(6), np.arange(6), indexing="ij")
    rows = (6 * bi[:, None, None] + rr[None]).ravel()
    cols = (6 * bj[:, None, None] + cc[None]).ravel()
    return sp.csc_matrix((blocks.ravel(), (rows, cols)), shape=(6 * N, 6 * N))


def solve_direct(D, C, pi, pj, active, n_active, b) -> np.ndarray:
    """Y = R^-1 b by sparse LU (SuperLU), returned as (N, 6)."""
    R = to_sparse(D, C, pi, pj, active, n_active)
    y = spla.splu(R).solve(np.ascontiguousarray(b).ravel())
    return y.reshape(-1, 6)


# --------------------------------------------------------------------------------------------
# D-ILU preconditioned CG with the Eisenstat trick.
#
# A = L + D_A + L^T (block lower part L from the pairs), F = Dt + L with the D-ILU pivots
# Dt_j = A_jj - sum_{i<j, i~j} A_ji Dt_i^-1 A_ij (no fill), M = F Dt^-1 F^T. CG runs on
# A' = F^-1 A F^-T with the preconditioner Dt (same spectrum as M^-1 A), and
# A' v = t + F^-1 (v - K t), t = F^-T v, K = 2 Dt - D_A: one backward and one forward block
# sweep, i.e. each pair once in each direction, the work of one matrix-vector product.
# Convergence is declared on the residual of the original system, ||b - A x|| <= tol ||b||,
# as in :func:`pcg`.
# --------------------------------------------------------------------------------------------


@njit(cache=True)
def _pair_block(C, p, O):
    """Explicit off-diagonal block (rows i, columns j) of pair p into O (6, 6)."""
    X, Y, bi, bj, cij = C[p, 0], C[p, 1], C[p, 2], C[p, 3], C[p, 4]
    n0, n1, n2 = C[p, 5], C[p, 6], C[p, 7]
    n = (n0, n1, n2)
    for r in range(3):
        for c in range(3):
            nn = n[r] * n[c]
            pp = (1.0 if r == c else 0.0) - nn
            O[r, c] = -(X * nn + Y * pp)
            O[r + 3, c + 3] = cij * pp
    # K = [n]_x
    O[0, 3], O[0, 4], O[0, 5] = 0.0, -bj * n2, bj * n1
    O[1, 3], O[1, 4], O[1, 5] = bj * n2, 0.0, -bj * n0
    O[2, 3], O[2, 4], O[2, 5] = -bj * n1, bj * n0, 0.0
    O[3, 0], O[3, 1], O[3, 2] = 0.0, -bi * n2, bi * n1
    O[4, 0], O[4, 1], O[4, 2] = bi * n2, 0.0, -bi * n0
    O[5, 0], O[5, 1], O[5, 2] = -bi * n1, bi * n0, 0.0


@njit(cache=True)
def dilu_setup(D, C, pi, pj, active, n_active, Dt, Dtinv, byj):
    """D-ILU pivots Dt and their inverses Dtinv (N, 6, 6); ``byj`` receives the active pair
    indices ordered by their larger particle index pj (for the forward sweep).

    Needs the active pairs ordered by pi (as :func:`polysusp.sim.resistance.assemble` lists
    them). Returns -1, or the first particle whose pivot is not positive definite."""
    N = D.shape[0]
    for i in range(N):
        for r in range(6):
            for c in range(6):
                Dt[i, r, c] = D[i, r, c]
    # pairs by pj (counting sort, stable in pi)
    cnt = np.zeros(N + 1, dtype=np.int64)
    for q in range(n_active):
        cnt[pj[active[q]] + 1] += 1
    for i in range(N):
        cnt[i + 1] += cnt[i]
    for q in range(n_active):
        j = pj[active[q]]
        byj[cnt[j]] = active[q]
        cnt[j] += 1
    O = np.zeros((6, 6))
    T = np.zeros((6, 6))
    one = np.zeros((1, 6, 6))
    onei = np.zeros((1, 6, 6))
    q = 0
    for j in range(N):
        # all pairs (i, j) with i < j: their pivots Dt_i are final (i < j)
        while q < n_active and pj[byj[q]] == j:
            p = byj[q]
            i = pi[p]
            _pair_block(C, p, O)
            # T = Dtinv_i O ; Dt_j -= O^T T
            for r in range(6):
                for c in range(6):
                    s = 0.0
                    for k in range(6):
                        s += Dtinv[i, r, k] * O[k, c]
                    T[r, c] = s
            for r in range(6):
                for c in range(r, 6):
                    s = 0.0
                    for k in range(6):
                        s += O[k, r] * T[k, c]
                    Dt[j, r, c] -= s
                    if c != r:
                        Dt[j, c, r] -= s
            q += 1
        one[0] = Dt[j]
        if block_inverses(one, onei) >= 0:
            return j
        Dtinv[j] = onei[0]
    return -1


@njit(cache=True)
def _backward(C, pi, pj, active, n_active, Dtinv, v, t):
    """t = F^-T v: t_i = Dt_i^-1 (v_i - sum_{j>i} A_ij t_j), i = N-1 .. 0 (pairs by pi)."""
    N = v.shape[0]
    acc = np.zeros(6)
    neg = np.zeros(6)
    q = n_active - 1
    for i in range(N - 1, -1, -1):
        for r in range(6):
            acc[r] = v[i, r]
        while q >= 0 and pi[active[q]] == i:
            p = active[q]
            for r in range(6):
                neg[r] = 0.0
            _pair_product(C, p, t, pj[p], C[p, 3], C[p, 2], neg)
            for r in range(6):
                acc[r] -= neg[r]
            q -= 1
        for r in range(6):
            s = 0.0
            for c in range(6):
                s += Dtinv[i, r, c] * acc[c]
            t[i, r] = s


@njit(cache=True)
def _forward(C, pi, pj, byj, n_active, Dtinv, w, s_out):
    """s = F^-1 w: s_j = Dt_j^-1 (w_j - sum_{i<j} A_ji s_i), j = 0 .. N-1 (pairs by pj)."""
    N = w.shape[0]
    acc = np.zeros(6)
    neg = np.zeros(6)
    q = 0
    for j in range(N):
        for r in range(6):
            acc[r] = w[j, r]
        while q < n_active and pj[byj[q]] == j:
            p = byj[q]
            for r in range(6):
                neg[r] = 0.0
            _pair_product(C, p, s_out, pi[p], -C[p, 2], -C[p, 3], neg)
            for r in range(6):
                acc[r] -= neg[r]
            q += 1
        for r in range(6):
            s = 0.0
            for c in range(6):
                s += Dtinv[j, r, c] * acc[c]
            s_out[j, r] = s


@njit(cache=True)
def _blockmul(B, u, out):
    """out_i = B_i u_i for (N, 6, 6) blocks."""
    for i in range(B.shape[0]):
        for r in range(6):
            s = 0.0
            for c in range(6):
                s += B[i, r, c] * u[i, c]
            out[i, r] = s


@njit(cache=True)
def _apply_transformed(C, pi, pj, active, byj, n_active, Dtinv, K, v, t, w, out):
    """out = A' v = t + F^-1 (v - K t), t = F^-T v (the Eisenstat form)."""
    _backward(C, pi, pj, active, n_active, Dtinv, v, t)
    _blockmul(K, t, w)
    for i in range(v.shape[0]):
        for r in range(6):
            w[i, r] = v[i, r] - w[i, r]
    _forward(C, pi, pj, byj, n_active, Dtinv, w, out)
    for i in range(v.shape[0]):
        for r in range(6):
            out[i, r] += t[i, r]


@njit(cache=True)
def _times_F(C, pi, pj, byj, n_active, Dt, u, out):
    """out = F u = Dt u + L u: (F u)_j = Dt_j u_j + sum_{i<j} A_ji u_i."""
    _blockmul(Dt, u, out)
    acc = np.zeros(6)
    for q in range(n_active):
        p = byj[q]
        for r in range(6):
            acc[r] = 0.0
        _pair_product(C, p, u, pi[p], -C[p, 2], -C[p, 3], acc)
        j = pj[p]
        for r in range(6):
            out[j, r] += acc[r]


@njit(cache=True)
def _times_FT(C, pi, pj, active, n_active, Dt, u, out):
    """out = F^T u = Dt u + L^T u: (F^T u)_i = Dt_i u_i + sum_{j>i} A_ij u_j."""
    _blockmul(Dt, u, out)
    acc = np.zeros(6)
    for q in range(n_active):
        p = active[q]
        for r in range(6):
            acc[r] = 0.0
        _pair_product(C, p, u, pj[p], C[p, 3], C[p, 2], acc)
        i = pi[p]
        for r in range(6):
            out[i, r] += acc[r]


@njit(cache=True)
def pcg_dilu(D, C, pi, pj, active, n_active, Dt, Dtinv, K, byj, b, y, tol, maxiter, work,
             reduction=1.0):
    """D-ILU preconditioned CG (Eisenstat form, see above); y: initial guess in, solution out.

    Dt, Dtinv, byj from :func:`dilu_setup`; K (N, 6, 6) and work (7, N, 6) are scratch.
    Stops when ||b - A y|| <= t ||b||, t = :func:`_stopping_tol` (tol, reduction) (checked on
    the true residual). Returns
    (iterations, relative residual); iterations = -1 if not converged in maxiter."""
    N = D.shape[0]
    bnorm = math.sqrt(_dot(b, b))
    if bnorm == 0.0:
        y[:, :] = 0.0
        return 0, 0.0
    for i in range(N):
        for r in range(6):
            for c in range(6):
                K[i, r, c] = 2.0 * Dt[i, r, c] - D[i, r, c]
    r_, z, p, q, t, w, u = work[0], work[1], work[2], work[3], work[4], work[5], work[6]
    # x0 -> transformed unknown u = F^T x0; r' = F^-1 b - A' u
    _times_FT(C, pi, pj, active, n_active, Dt, y, u)
    _forward(C, pi, pj, byj, n_active, Dtinv, b, r_)
    _apply_transformed(C, pi, pj, active, byj, n_active, Dtinv, K, u, t, w, q)
    for i in range(N):
        for a in range(6):
            r_[i, a] -= q[i, a]
    # true residual r = F r'
    _times_F(C, pi, pj, byj, n_active, Dt, r_, w)
    rtrue = math.sqrt(_dot(w, w))
    tol = _stopping_tol(tol, reduction, rtrue, bnorm)
    if rtrue <= tol * bnorm:
        return 0, rtrue / bnorm
    rp = math.sqrt(_dot(r_, r_))
    target = tol * bnorm * rp / rtrue  # proxy target on ||r'||, refined at each check
    _blockmul(Dt, r_, z)
    rz = _dot(r_, z)
    p[:, :] = z
    it = 0
    while it < maxiter:
        it += 1
        _apply_transformed(C, pi, pj, active, byj, n_active, Dtinv, K, p, t, w, q)
        pq = _dot(p, q)
        if pq <= 0.0:
            break
        alpha = rz / pq
        rr = _update(u, p, r_, q, alpha)
        rp = math.sqrt(rr)
        if rp <= target:
            _times_F(C, pi, pj, byj, n_active, Dt, r_, w)
            rtrue = math.sqrt(_dot(w, w))
            if rtrue <= tol * bnorm:
                _backward(C, pi, pj, active, n_active, Dtinv, u, y)
                return it, rtrue / bnorm
            target = 0.9 * tol * bnorm * rp / rtrue
        _blockmul(Dt, r_, z)
        rz_new = _dot(r_, z)
        _direction(p, z, rz_new / rz)
        rz = rz_new
    _backward(C, pi, pj, active, n_active, Dtinv, u, y)
    return -1, rtrue / bnorm


class DiluSolver:
    """Scratch arrays and driver of :func:`pcg_dilu` for one system size N (reused per solve).

    ``solve(D, C, pi, pj, active, n_active, Dinv, b, y, tol, maxiter)`` returns (iterations,
    relative residual, preconditioner): "dilu", or "jacobi" when a D-ILU pivot is not positive
    definite (possible for an incomplete factorisation); then block-Jacobi :func:`pcg` solves
    with ``Dinv``, which the caller has computed."""

    def __init__(self, N: int):
        self.Dt = np.zeros((N, 6, 6))
        self.Dtinv = np.zeros((N, 6, 6))
        self.K = np.zeros((N, 6, 6))
        self.work = np.zeros((7, N, 6))
        self.byj = np.zeros(0, dtype=np.int64)
        self._buf = np.zeros((1, N, 6))

    def solve(self, D, C, pi, pj, active, n_active, Dinv, b, y, tol, maxiter, reduction=1.0):
        if self.byj.size < n_active:
            self.byj = np.zeros(max(n_active, 2 * self.byj.size), dtype=np.int64)
        if dilu_setup(D, C, pi, pj, active, n_active, self.Dt, self.Dtinv, self.byj) < 0:
            it, res = pcg_dilu(D, C, pi, pj, active, n_active, self.Dt, self.Dtinv, self.K,
                               self.byj, b, y, tol, maxiter, self.work, reduction)
            return it, res, "dilu"
        w = self.work
        it, res = pcg(D, C, pi, pj, active, n_active, self._buf, Dinv, b, y, tol, maxiter,
                      w[0], w[1], w[2], w[3], reduction)
        return it, res, "jacobi"
