"""Engine speed: steps per strain unit, ms per step, CPU seconds per strain unit.

Usage: python benchmarks/bench_engine.py [--cases ref500,bi2_500,ref1000] [--transient 0.3]
       [--measure 0.2] [--solver pcg] [--tol 1e-6] [--threads 1] [--springs explicit]
Cases follow the reference table of issue 4 (LF_DEM, one core: 403, 291, 1286 CPU s/strain).
Physical settings: tangential lubrication, roughness 1e-3, cutoff 0.5, mu 0.2, kn 2000,
kt 1000, disp_max 1e-3, tc 1e-3.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from polysusp.psd import bidisperse_radii
from polysusp.sim.engine import Engine
from polysusp.sim.initial import random_configuration
from polysusp.sim.params import LFDEM_SCHEME, ModelParams

CASES = {  # name: (delta, zeta, N, phi, LF_DEM CPU s per strain)
    "ref500": (1.4, 0.5, 500, 0.55, 403.0),
    "bi2_500": (2.0, 0.65, 500, 0.58, 291.0),
    "ref1000": (1.4, 0.5, 1000, 0.55, 1286.0),
    "ref250": (1.4, 0.5, 250, 0.55, float("nan")),
    "ref2000": (1.4, 0.5, 2000, 0.55, float("nan")),
}


def run_case(name, transient, measure, params, seed=1, threads=1):
    delta, zeta, n, phi, ref = CASES[name]
    a, _ = bidisperse_radii(delta, zeta, n)
    x, box = random_configuration(a, phi, seed)
    eng = Engine(x, a, box, params, threads=threads)  # the engine sets numba's thread count
    while eng.strain < transient:
        eng.step()
    s0, n0 = eng.strain, eng.n_steps
    t0, c0 = time.perf_counter(), time.process_time()
    iters = []
    while eng.strain < transient + measure:
        eng.step()
        iters.append(eng.last_iterations)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    ds, steps = eng.strain - s0, eng.n_steps - n0
    smp = eng.sample()
    return {"case": name, "N": n, "phi": phi, "steps_per_strain": steps / ds, "ms_per_step": 1e3 * wall / steps,
                "cpu_s_per_strain": cpu / ds, "wall_s_per_strain": wall / ds, "lfdem_cpu_s": ref,
                "iters": float(np.mean(iters)), "eta_r": smp.eta_r, "max_overlap": smp.max_overlap}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--cases", default="ref500,bi2_500,ref1000")
    ap.add_argument("--transient", type=float, default=0.3)
    ap.add_argument("--measure", type=float, default=0.2)
    ap.add_argument("--solver", default="pcg")
    ap.add_argument("--tol", type=float, default=1e-6)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--disp-max", type=float, default=1e-3)
    ap.add_argument("--springs", default="explicit",
                    help="explicit (LF_DEM's scheme, as in the table; the reduction is then "
                         "off) or implicit (the engine's default; use with --disp-max 2e-3 "
                         "--tol 1e-3)")
    args = ap.parse_args()
    scheme = dict(LFDEM_SCHEME) if args.springs == "explicit" else {"springs": args.springs}
    scheme.update(disp_max=args.disp_max, solver_tol=args.tol)
    params = ModelParams(mu=0.2, kn=2000.0, kt=1000.0, tc=1e-3, solver=args.solver, **scheme)
    cols = ["case", "N", "phi", "steps_per_strain", "ms_per_step", "cpu_s_per_strain",
            "lfdem_cpu_s", "iters", "eta_r", "max_overlap"]
    print(" | ".join(cols))
    for name in args.cases.split(","):
        r = run_case(name, args.transient, args.measure, params, threads=args.threads)
        print(" | ".join(f"{r[c]:.4g}" if isinstance(r[c], float) else str(r[c]) for c in cols),
              flush=True)


if __name__ == "__main__":
    main()
