"""Matched runs: D-ILU CG (default since issue 11) against block-Jacobi CG (8325d2a's solver).

Same initial configurations and parameters, both solvers at the same stopping rule
(||b - A x|| <= 1e-6 ||b||); the trajectories differ only at the solver tolerance and then
decorrelate (chaos), so the time averages must agree within their errors. For each phi and
seed prints eta_r, N1, N2, Pi with block errors for both solvers, the seed-pooled means and
their difference in units of the combined error, and the CPU per strain.
Usage: python validation/matched_solvers.py [--n 250] [--phis 0.58,0.6] [--seeds 1,2]
       [--delta 2 --zeta 0.65] [--strain 4] [--transient 1] [--kn 2e4]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from common import block_mean, sampled_run

from polysusp.psd import bidisperse_radii
from polysusp.sim.engine import Engine
from polysusp.sim.initial import random_configuration
from polysusp.sim.params import LFDEM_SCHEME, ModelParams

FIELDS = ("eta_r", "N1", "N2", "Pi")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--n", type=int, default=250)
    ap.add_argument("--phis", default="0.58,0.6")
    ap.add_argument("--seeds", default="1,2")
    ap.add_argument("--delta", type=float, default=2.0)
    ap.add_argument("--zeta", type=float, default=0.65)
    ap.add_argument("--strain", type=float, default=4.0)
    ap.add_argument("--transient", type=float, default=1.0)
    ap.add_argument("--block", type=float, default=0.5)
    ap.add_argument("--kn", type=float, default=2.0e4)
    args = ap.parse_args()
    a, _ = bidisperse_radii(args.delta, args.zeta, args.n)
    for phi in (float(v) for v in args.phis.split(",")):
        pooled = {s: {f: [] for f in FIELDS} for s in ("pcg", "dilu")}
        for seed in (int(v) for v in args.seeds.split(",")):
            x, box = random_configuration(a, phi, seed)
            for solver in ("pcg", "dilu"):
                p = ModelParams(mu=0.2, kn=args.kn, kt=args.kn / 2, solver=solver,
                                **LFDEM_SCHEME)
                eng = Engine(x, a, box, p)
                t0 = time.process_time()
                d = sampled_run(eng, args.strain, FIELDS)
                cpu = (time.process_time() - t0) / args.strain
                stats = {f: block_mean(d[:, 0], d[:, k + 1], args.transient, args.block)[:2]
                         for k, f in enumerate(FIELDS)}
                for f in FIELDS:
                    pooled[solver][f].append(stats[f])
                print(f"phi={phi} seed={seed} {solver:4}: " + "  ".join(
                    f"{f}={m:.2f}+-{e:.2f}" for f, (m, e) in stats.items())
                    + f"  cpu_s/strain={cpu:.0f}", flush=True)
        for f in FIELDS:
            (m0, e0), (m1, e1) = ((np.mean([m for m, _ in pooled[s][f]]),
                                   np.sqrt(np.sum([e**2 for _, e in pooled[s][f]]))
                                   / len(pooled[s][f])) for s in ("pcg", "dilu"))
            print(f"phi={phi} {f}: pcg {m0:.2f}+-{e0:.2f}, dilu {m1:.2f}+-{e1:.2f}, "
                  f"difference {(m1 - m0) / np.hypot(e0, e1):+.2f} combined sigma")


if __name__ == "__main__":
    main()
