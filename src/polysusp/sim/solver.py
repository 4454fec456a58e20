"""Solvers for the block-sparse SPD system R_FU Y = b (model.md 5.2-5.3).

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
    """acc += block(p) applied to y[j] in matrix-free form (model.md 3.5):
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
def matvec(D, C, pi, pj, active, n_active, y, out):
    """out = R y (serial: diagonal blocks, then each active pair once, both directions)."""
    N = D.shape[0]
    for i in range(N):
        for r in range(6):
            s = 0.0
            for c in range(6):
                s += D[i, r, c] * y[i, c]
            out[i, r] = s
    acc_i = np.zeros(6)
    acc_j = np.zeros(6)
    for q in range(n_active):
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


@njit(cache=True, parallel=True)
def matvec_parallel(D, C, pi, pj, kind, adj_ptr, adj_pair, y, out):
    """out = R y gathered one particle row at a time over numba threads.

    ``adj_ptr``/``adj_pair``: CSR list of the pairs of each particle (see :func:`adjacency`);
    pairs of kind 0 (beyond the lubrication range) carry no block and are skipped.
    """
    for i in prange(D.shape[0]):
        acc = np.zeros(6)
        for r in range(6):
            for c in range(6):
                acc[r] += D[i, r, c] * y[i, c]
        for k in range(adj_ptr[i], adj_ptr[i + 1]):
            p = adj_pair[k]
            if kind[p] == 0:
                continue
            if pi[p] == i:
                _pair_product(C, p, y, pj[p], C[p, 3], C[p, 2], acc)
            else:
                _pair_product(C, p, y, pi[p], -C[p, 2], -C[p, 3], acc)
        for r in range(6):
            out[i, r] = acc[r]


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
def _apply(D, C, pi, pj, active, n_active, kind, adj_ptr, adj_pair, y, out, parallel):
    if parallel:
        matvec_parallel(D, C, pi, pj, kind, adj_ptr, adj_pair, y, out)
    else:
        matvec(D, C, pi, pj, active, n_active, y, out)


@njit(cache=True)
def pcg(D, C, pi, pj, active, n_active, kind, adj_ptr, adj_pair, parallel, Dinv, b, y, tol,
        maxiter, r, z, p, q):
    """Block-Jacobi preconditioned CG; y holds the initial guess and receives the solution.

    ``parallel`` selects the threaded matrix-vector product (needs ``adj_ptr``/``adj_pair``).
    Returns (iterations, relative residual); iterations = -1 if not converged in maxiter.
    """
    bnorm = math.sqrt(_dot(b, b))
    if bnorm == 0.0:
        y[:, :] = 0.0
        return 0, 0.0
    _apply(D, C, pi, pj, active, n_active, kind, adj_ptr, adj_pair, y, q, parallel)
    for i in range(y.shape[0]):
        for a in range(6):
            r[i, a] = b[i, a] - q[i, a]
    rnorm = math.sqrt(_dot(r, r))
    if rnorm <= tol * bnorm:
        return 0, rnorm / bnorm
    _precondition(Dinv, r, z)
    p[:, :] = z
    rz = _dot(r, z)
    for it in range(1, maxiter + 1):
        _apply(D, C, pi, pj, active, n_active, kind, adj_ptr, adj_pair, p, q, parallel)
        pq = _dot(p, q)
        if pq <= 0.0:
            return -1, rnorm / bnorm
        alpha = rz / pq
        rr = 0.0
        for i in range(y.shape[0]):
            for a in range(6):
                y[i, a] += alpha * p[i, a]
                r[i, a] -= alpha * q[i, a]
                rr += r[i, a] * r[i, a]
        rnorm = math.sqrt(rr)
        if rnorm <= tol * bnorm:
            return it, rnorm / bnorm
        _precondition(Dinv, r, z)
        rz_new = _dot(r, z)
        beta = rz_new / rz
        rz = rz_new
        for i in range(y.shape[0]):
            for a in range(6):
                p[i, a] = z[i, a] + beta * p[i, a]
    return -1, rnorm / bnorm


def adjacency(pi, pj, n):
    """CSR lists of the pairs of each particle: (adj_ptr (n+1,), adj_pair)."""
    ends = np.concatenate([pi, pj])
    pairs = np.concatenate([np.arange(pi.size), np.arange(pj.size)])
    order = np.argsort(ends, kind="stable")
    adj_pair = np.ascontiguousarray(pairs[order], dtype=np.int64)
    counts = np.bincount(ends, minlength=n)
    adj_ptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(counts, out=adj_ptr[1:])
    return adj_ptr, adj_pair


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
