"""Convergence of the step bound disp_max, explicit and implicit springs (issue 11).

A random mono packing (N = 250, phi = 0.6, mu = 0.2, kn = 5e4, kt = kn/2) is sheared for
``--pre`` strain with LF_DEM's scheme; from that state, runs of ``--strain`` with each
(springs, disp_max) setting are compared on the same window: mean eta_r, N2, Pi after the
first 0.1 strain, steps and CPU seconds. On a trajectory this short, runs that agree to
three digits follow the same path; a systematic shift means the step is too long.

Usage: python validation/step_convergence.py [--n 250] [--phi 0.6] [--pre 0.5]
       [--strain 0.4] [--settings explicit:5e-4,explicit:1e-3,midpoint:2e-3:integrator=euler,...]
A setting is springs:disp_max, then optional key=value ModelParams fields (solver,
solver_tol, solver_reduction); implicit and midpoint springs use D-ILU unless solver= is
given; the tolerance is 1e-6 and the reduction 1 unless given.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from common import sampled_run

from polysusp.sim.engine import Engine
from polysusp.sim.initial import random_configuration
from polysusp.sim.params import LFDEM_SCHEME, ModelParams

DEFAULT_SETTINGS = ("explicit:5e-4,explicit:1e-3,explicit:2e-3,explicit:4e-3,"
                    "implicit:1e-3,implicit:2e-3,implicit:4e-3,implicit:8e-3")


def setting(springs: str, dmax: str, extra: list[str]) -> dict:
    """ModelParams keywords of one ``springs:disp_max[:key=value...]`` item; implicit and
    midpoint springs default to the D-ILU solver, all to tolerance 1e-6 without the warm-start
    reduction (the engine's settings up to 8325d2a); values of numeric keys are floats."""
    kw = {**LFDEM_SCHEME, "springs": springs, "disp_max": float(dmax),
          "solver": "pcg" if springs == "explicit" else "dilu"}
    for item in extra:
        key, value = item.split("=")
        kw[key] = value if key in ("solver", "integrator") else float(value)
    return kw


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=250)
    ap.add_argument("--phi", type=float, default=0.6)
    ap.add_argument("--kn", type=float, default=5e4)
    ap.add_argument("--pre", type=float, default=0.5)
    ap.add_argument("--strain", type=float, default=0.4)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--settings", default=DEFAULT_SETTINGS)
    args = ap.parse_args()
    a = np.ones(args.n)
    x, box = random_configuration(a, args.phi, args.seed)
    base = dict(mu=0.2, kn=args.kn, kt=args.kn / 2)
    pre = Engine(x, a, box, ModelParams(**base, **setting("explicit", "1e-3", [])))
    while pre.strain < args.pre - 1e-12:
        pre.step(max_dt=args.pre - pre.strain)
    state = pre.get_state()
    print(f"N={args.n} phi={args.phi} kn={args.kn:g}: sheared {args.pre} strain "
          f"({pre.n_steps} steps); then {args.strain} strain per setting, mean after 0.1")
    for item in args.settings.split(","):
        springs, dmax, *extra = item.split(":")
        params = ModelParams(**base, **setting(springs, dmax, extra))
        eng = Engine.from_state(state, params)
        s0, n0, t0 = eng.strain, eng.n_steps, time.process_time()
        rows = sampled_run(eng, s0 + args.strain, ("eta_r", "N2", "Pi", "max_overlap"))
        cpu = time.process_time() - t0
        keep = rows[:, 0] >= s0 + 0.1 - 1e-9
        m = rows[keep, 1:].mean(axis=0)
        trace = " ".join(f"{v:.0f}" for v in rows[::4, 1])
        print(f"{item:40s}: eta_r={m[0]:7.1f} N2={m[1]:7.1f} "
              f"Pi={m[2]:7.1f} max_ov={rows[keep, 4].mean():.3f} "
              f"steps/strain={(eng.n_steps - n0) / args.strain:6.0f} "
              f"cpu_s/strain={cpu / args.strain:6.1f}  eta_r every 0.04: {trace}", flush=True)


if __name__ == "__main__":
    main()
