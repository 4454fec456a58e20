"""Matched runs: implicit tangential springs against LF_DEM's explicit scheme (issue 11).

Baseline (the ``ModelParams`` defaults, LF_DEM's scheme): springs explicit in the
predictor-corrector, block-Jacobi CG, disp_max = 1e-3. Variants: ``implicit_2e-3`` (springs
of sticking contacts linearly implicit, D-ILU preconditioned CG, disp_max = 2e-3) and
``implicit_1e-3`` (the same at the baseline's step bound). All start from
the same random configuration per seed, with the same fixed kn (``initial_stiffness(phi)``, kt
= kn/2) and mu = 0.2. For each case and variant the script pools the block means (blocks of
``--block`` strain after ``--transient``) of all seeds and prints eta_r, N1, N2, Pi as mean +-
standard error, their difference in combined sigma, steps and CPU seconds per strain.

Usage: python validation/matched_springs.py [--cases mono_0.60,bi2_0.58] [--n 250]
       [--seeds 1,2] [--variants baseline,implicit_2e-3] [--strain 3] [--transient 1]
       [--block 0.5] [--jobs 1] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
from common import sampled_run

from polysusp.psd import bidisperse_radii
from polysusp.sim.engine import Engine
from polysusp.sim.initial import random_configuration
from polysusp.sim.params import ModelParams
from polysusp.sim.stiffness import initial_stiffness

FIELDS = ("eta_r", "N1", "N2", "Pi", "max_overlap")
CASES = {  # name: (delta, zeta, phi); delta = 1 is monodisperse
    "mono_0.60": (1.0, 0.0, 0.60),
    "bi2_0.58": (2.0, 0.65, 0.58),
}
VARIANTS = {
    "baseline": {},
    "implicit_2e-3": dict(springs="implicit", solver="dilu", disp_max=2e-3),
    "implicit_1e-3": dict(springs="implicit", solver="dilu", disp_max=1e-3),
}


def radii(delta: float, zeta: float, n: int) -> np.ndarray:
    return np.ones(n) if delta == 1.0 else bidisperse_radii(delta, zeta, n)[0]


def one_run(case: str, variant: str, seed: int, n: int, strain: float) -> dict:
    delta, zeta, phi = CASES[case]
    a = radii(delta, zeta, n)
    x, box = random_configuration(a, phi, seed)
    kn = initial_stiffness(phi)
    params = ModelParams(mu=0.2, kn=kn, kt=kn / 2, **VARIANTS[variant])
    eng = Engine(x, a, box, params)
    t0 = time.process_time()
    rows = sampled_run(eng, strain, FIELDS)
    return {"case": case, "variant": variant, "seed": seed, "kn": kn, "rows": rows.tolist(),
            "steps": eng.n_steps, "cpu": time.process_time() - t0}


def blocks(rows: np.ndarray, start: float, block: float) -> np.ndarray:
    """Block means (n_blocks, n_fields) of the samples at strain >= start."""
    s = rows[:, 0]
    out = []
    for lo in np.arange(start, s.max() - 1e-9, block):
        m = (s >= lo - 1e-9) & (s < lo + block - 1e-9)
        if m.sum():
            out.append(rows[m, 1:].mean(axis=0))
    return np.array(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", default="mono_0.60,bi2_0.58")
    ap.add_argument("--n", type=int, default=250)
    ap.add_argument("--seeds", default="1,2")
    ap.add_argument("--strain", type=float, default=3.0)
    ap.add_argument("--transient", type=float, default=1.0)
    ap.add_argument("--block", type=float, default=0.5)
    ap.add_argument("--variants", default="baseline,implicit_2e-3",
                    help=f"two or more of {', '.join(VARIANTS)}; each compared with the first")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--json", help="write all runs here")
    args = ap.parse_args()
    cases = args.cases.split(",")
    seeds = [int(s) for s in args.seeds.split(",")]
    variants = args.variants.split(",")
    jobs = [(c, v, s, args.n, args.strain) for c in cases for s in seeds for v in variants]
    with ProcessPoolExecutor(args.jobs) as pool:
        runs = list(pool.map(one_run, *zip(*jobs)))
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"args": vars(args), "runs": runs}, fh)
    print(f"N = {args.n}, seeds {seeds}, strain {args.strain}, transient {args.transient}, "
          f"blocks of {args.block}")
    for case in cases:
        stats = {}
        for variant in variants:
            rs = [r for r in runs if r["case"] == case and r["variant"] == variant]
            b = np.concatenate([blocks(np.array(r["rows"]), args.transient, args.block)
                                for r in rs])
            mean, err = b.mean(axis=0), b.std(axis=0, ddof=1) / np.sqrt(len(b))
            stats[variant] = (mean, err)
            cpu = sum(r["cpu"] for r in rs) / (len(rs) * args.strain)
            steps = sum(r["steps"] for r in rs) / (len(rs) * args.strain)
            print(f"{case} {variant:10s} kn={rs[0]['kn']:.0f} " + "  ".join(
                f"{f}={m:.1f}+-{e:.1f}" for f, m, e in zip(FIELDS, mean, err))
                + f"  steps/strain={steps:.0f}  cpu_s/strain={cpu:.1f}", flush=True)
        m0, e0 = stats[variants[0]]
        for variant in variants[1:]:
            m1, e1 = stats[variant]
            z = (m1 - m0) / np.hypot(e0, e1)
            print(f"{case} {variant} - {variants[0]} [combined sigma]: " + "  ".join(
                f"{f}={v:+.2f}" for f, v in zip(FIELDS, z)))


if __name__ == "__main__":
    main()
