"""Linear-solver comparison on sheared dense configurations (decided: block-Jacobi PCG).

For each N: shear a bidisperse 1:1.4 suspension at phi = 0.55 to strain 0.3, then time one
solve of R_FU Y = b with (a) PCG from a cold start, (b) PCG warm-started from the previous
step's solution (what the engine does), (c) scipy SuperLU, (d) CHOLMOD through cholespy
(if installed), and report the stress error of PCG at several tolerances against a 1e-13
reference. Usage: python benchmarks/bench_solvers.py [--sizes 250,500,1000] [--threads 2]
"""

from __future__ import annotations

import argparse
import time
from dataclasses import replace

import numpy as np
import scipy.sparse.linalg as spla

from polysusp.psd import bidisperse_radii
from polysusp.sim import solver as S
from polysusp.sim.engine import Engine
from polysusp.sim.initial import random_configuration
from polysusp.sim.params import LFDEM_SCHEME, ModelParams


def _timed(fn, repeat=3):
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def measure(n, p, args):
    """Time the solvers on one sheared configuration of N = n and print a table row."""
    a, _ = bidisperse_radii(1.4, 0.5, n)
    x, box = random_configuration(a, 0.55, 1)
    e = Engine(x, a, box, p)
    while e.strain < args.strain:
        e.step()
    state = e.get_state()
    e._solve()  # assemble at the current configuration; e.state.Y is the converged solution
    y_ref = e.state.Y.copy()
    S.block_inverses(e.work.D, e.work.Dinv)
    w = [np.zeros((e.N, 6)) for _ in range(4)]

    def pcg(y0, parallel=False):
        y = y0.copy()
        buf = np.zeros((args.threads if parallel else 1, e.N, 6))
        it, _ = S.pcg(e.work.D, e.pairs.C, e.state.pi, e.state.pj, e.pairs.active,
                      e.pairs.n_active, buf, e.work.Dinv, e.work.b, y, 1e-6, 20000, *w)
        return it

    t_cold, it_cold = _timed(lambda: pcg(np.zeros_like(y_ref)))
    y_prev = Engine.from_state(state, p).Y  # previous step's solution (warm start)
    t_warm, it_warm = _timed(lambda: pcg(y_prev))
    import numba

    numba.set_num_threads(args.threads)
    t_par, _ = _timed(lambda: pcg(y_prev, True))
    numba.set_num_threads(1)
    R = S.to_sparse(e.work.D, e.pairs.C, e.state.pi, e.state.pj, e.pairs.active, e.pairs.n_active)
    t_lu, _ = _timed(lambda: spla.splu(R).solve(e.work.b.ravel()), repeat=1)
    try:
        from cholespy import CholeskySolverD, MatrixType

        coo = R.tocoo()

        def chol():
            c = CholeskySolverD(R.shape[0], coo.row.astype(np.int32),
                                coo.col.astype(np.int32), coo.data, MatrixType.COO)
            out = np.zeros(R.shape[0])
            c.solve(e.work.b.ravel().copy(), out)
            return out

        t_ch, _ = _timed(chol, repeat=1)
    except ImportError:
        t_ch = float("nan")
    ref = Engine.from_state(state, replace(p, solver_tol=1e-13)).sample().eta_r
    errs = []
    for tol in (1e-4, 1e-5, 1e-6, 1e-8):
        eta = Engine.from_state(state, replace(p, solver_tol=tol)).sample().eta_r
        errs.append(abs(eta - ref) / ref)
    print(f"{n} | {1e3 * t_cold:.1f} ({it_cold}) | {1e3 * t_warm:.1f} ({it_warm}) | "
          f"{1e3 * t_par:.1f} | {1e3 * t_lu:.0f} | {1e3 * t_ch:.0f} | "
          + "/".join(f"{v:.1e}" for v in errs), flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--sizes", default="250,500,1000")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--strain", type=float, default=0.3)
    args = ap.parse_args()
    p = ModelParams(mu=0.2, kn=2000.0, kt=1000.0, **LFDEM_SCHEME)
    print("N | pcg_cold_ms (it) | pcg_warm_ms (it) | pcg_warm_threads_ms | splu_ms | cholmod_ms | "
          "eta_r rel. error at tol 1e-4/1e-5/1e-6/1e-8")
    for n in (int(v) for v in args.sizes.split(",")):
        measure(n, p, args)


if __name__ == "__main__":
    main()
