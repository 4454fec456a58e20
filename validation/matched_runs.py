"""Matched runs: production solver settings against strict ones (issue 4).

Same initial configuration and parameters, two solver settings: production (PCG, relative
residual 1e-6, LF_DEM step rule) and strict (PCG 1e-10, same step rule). Prints the time
averages with block errors and their difference in units of the combined error.
Usage: python validation/matched_runs.py [--n 250] [--phi 0.58] [--delta 2 --zeta 0.65]
       [--strain 6] [--transient 1] [--tols 1e-6,1e-10] [--disp-max 1e-3]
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


def run(x, a, box, params, strain):
    eng = Engine(x, a, box, params)
    t0 = time.process_time()
    rows = sampled_run(eng, strain, ("eta_r", "N2", "Pi"))
    return rows, eng.n_steps, time.process_time() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--n", type=int, default=250)
    ap.add_argument("--phi", type=float, default=0.58)
    ap.add_argument("--delta", type=float, default=2.0)
    ap.add_argument("--zeta", type=float, default=0.65)
    ap.add_argument("--strain", type=float, default=6.0)
    ap.add_argument("--transient", type=float, default=1.0)
    ap.add_argument("--tols", default="1e-6,1e-10")
    ap.add_argument("--disp-max", default="1e-3,1e-3")
    ap.add_argument("--kn", type=float, default=2000.0)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    a, _ = bidisperse_radii(args.delta, args.zeta, args.n)
    x, box = random_configuration(a, args.phi, args.seed)
    results = []
    for tol, dmax in zip((float(v) for v in args.tols.split(",")),
                         (float(v) for v in args.disp_max.split(","))):
        p = ModelParams(mu=0.2, kn=args.kn, kt=args.kn / 2,
                        **{**LFDEM_SCHEME, "solver_tol": tol, "disp_max": dmax})
        d, steps, cpu = run(x, a, box, p, args.strain)
        stats = {name: block_mean(d[:, 0], d[:, k], args.transient)[:2]
                 for k, name in ((1, "eta_r"), (2, "N2"), (3, "Pi"))}
        results.append(stats)
        print(f"tol={tol:.0e} disp_max={dmax:.0e}: " + "  ".join(
            f"{k}={m:.2f}+-{e:.2f}" for k, (m, e) in stats.items())
            + f"  steps/strain={steps / args.strain:.0f}  cpu_s/strain={cpu / args.strain:.1f}",
            flush=True)
    for name in results[0]:
        (m0, e0), (m1, e1) = results[0][name], results[1][name]
        print(f"{name}: difference {(m0 - m1) / np.hypot(e0, e1):+.2f} combined sigma")


if __name__ == "__main__":
    main()
