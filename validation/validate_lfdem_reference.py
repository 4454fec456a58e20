"""Validation against the reference LF_DEM run of issue 3 (not in CI; ~10 min on one core).

Bidisperse 1:1.4 equal volumes, N = 500, phi = 0.55, mu = 0.2, kn = 2000, kt = 1000,
tc = 1e-3, disp_max = 1e-3, 10 strain units, first strain discarded. LF_DEM (one seed,
strains 1-6, block errors): eta_r = 47.5 +- 1.0, N1 = -1.6 +- 1.6, N2 = -16.9 +- 1.0,
Pi = 60 +- 2.3.

Usage: python validation/validate_lfdem_reference.py [--strain 10] [--seed 1] [--kn 2000]
       [--springs implicit --disp-max 2e-3 --tol 1e-3 --reduction 0.03]   # engine defaults
Prints the time averages with block-average standard errors (blocks of 1 strain).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from common import block_mean, sampled_run

from polysusp.psd import bidisperse_radii
from polysusp.sim.engine import Engine
from polysusp.sim.initial import random_configuration
from polysusp.sim.params import ModelParams

REFERENCE = {"eta_r": (47.5, 1.0), "N1": (-1.6, 1.6), "N2": (-16.9, 1.0), "Pi": (60.0, 2.3)}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--strain", type=float, default=10.0)
    ap.add_argument("--transient", type=float, default=1.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--phi", type=float, default=0.55)
    ap.add_argument("--kn", type=float, default=2000.0)
    ap.add_argument("--disp-max", type=float, default=1e-3)
    ap.add_argument("--tol", type=float, default=1e-8)
    ap.add_argument("--solver", default="pcg")
    ap.add_argument("--springs", default="explicit",
                    help="explicit (LF_DEM's scheme, as in the reference) or the engine's "
                         "default since issue 11, implicit (with --disp-max 2e-3 --tol 1e-3 "
                         "--reduction 0.03)")
    ap.add_argument("--reduction", type=float, default=1.0,
                    help="warm-start reduction of the CG solves (ModelParams.solver_reduction)")
    ap.add_argument("--out", default=None, help="optional .npz with the time series")
    args = ap.parse_args()
    a, _ = bidisperse_radii(1.4, 0.5, args.n)
    x, box = random_configuration(a, args.phi, args.seed)
    p = ModelParams(mu=0.2, kn=args.kn, kt=args.kn / 2, tc=1e-3, disp_max=args.disp_max,
                    solver=args.solver, solver_tol=args.tol, springs=args.springs,
                    solver_reduction=args.reduction)
    eng = Engine(x, a, box, p)
    t0 = time.process_time()
    data = sampled_run(eng, args.strain, ("eta_r", "N1", "N2", "Pi", "max_overlap", "contact_number"))
    cpu = time.process_time() - t0
    if args.out:
        np.savez(args.out, data=data)
    print(f"N={args.n} phi={args.phi} kn={args.kn} strain={args.strain} steps={eng.n_steps} "
          f"steps/strain={eng.n_steps / args.strain:.0f} cpu_s/strain={cpu / args.strain:.1f}")
    for k, name in enumerate(["eta_r", "N1", "N2", "Pi"], start=1):
        m, e, nb = block_mean(data[:, 0], data[:, k], args.transient)
        ref = REFERENCE.get(name)
        z = (m - ref[0]) / np.hypot(e, ref[1]) if ref else np.nan
        print(f"{name:6s} = {m:8.3f} +- {e:6.3f} ({nb} blocks)   LF_DEM {ref[0]:6.1f} +- {ref[1]:.1f}"
              f"   difference {z:+.2f} combined sigma")
    keep = data[:, 0] >= args.transient
    print(f"max overlap / abar: max {data[keep, 5].max():.4f}, mean of sample maxima "
          f"{data[keep, 5].mean():.4f}; contact number {data[keep, 6].mean():.2f}")


if __name__ == "__main__":
    main()
