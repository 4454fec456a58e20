"""Matched runs: implicit tangential springs against LF_DEM's explicit scheme (issue 11).

Baseline (``params.LFDEM_SCHEME``, the engine's defaults up to 8325d2a): springs explicit in
the predictor-corrector, block-Jacobi CG at tolerance 1e-6, disp_max = 1e-3. Variants:
``implicit_2e-3`` (springs of sticking contacts linearly implicit, D-ILU preconditioned CG,
disp_max = 2e-3) and ``implicit_1e-3`` (the same at the baseline's step bound),
``midpoint_2e-3`` (the springs implicit over half the step bound, ``--springs midpoint``), all
at tolerance 1e-6; ``implicit_2e-3_pcg_1e-3_c0.03``: the engine's defaults since issue 11
(implicit springs, block-Jacobi CG at tolerance 1e-3 with the warm-start reduction 0.03,
disp_max = 2e-3); ``implicit_2e-3_pcg_3e-4`` the same at tolerance 3e-4 and
``implicit_2e-3_pcg_1e-3`` without the reduction. All start from the same random
configuration per seed, with the same fixed kn (``initial_stiffness(phi)``, kt = kn/2) and
mu = 0.2. For each case and variant the script pools the block means (blocks of
``--block`` strain after ``--transient``) of all seeds and prints eta_r, N1, N2, Pi as mean +-
standard error of the seed means, their difference in combined sigma, steps and CPU seconds
per strain. ``--from-json`` re-summarises saved runs.

Usage: python validation/matched_springs.py [--cases mono_0.60,bi2_0.58] [--n 250]
       [--seeds 1,2] [--variants baseline,implicit_2e-3] [--strain 3] [--transient 1]
       [--block 0.5] [--jobs 1] [--json FILE | --from-json FILE ...]
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from common import block_means, sampled_run

from polysusp.psd import bidisperse_radii
from polysusp.sim.engine import Engine
from polysusp.sim.initial import random_configuration
from polysusp.sim.params import LFDEM_SCHEME, ModelParams
from polysusp.sim.stiffness import initial_stiffness

FIELDS = ("eta_r", "N1", "N2", "Pi", "max_overlap")
CASES = {  # name: (delta, zeta, phi); delta = 1 is monodisperse
    "mono_0.60": (1.0, 0.0, 0.60),
    "bi2_0.58": (2.0, 0.65, 0.58),
}
VARIANTS = {  # LF_DEM's scheme and variants of it (tolerance 1e-6, no reduction) ...
    "baseline": dict(LFDEM_SCHEME),
    "implicit_2e-3": dict(LFDEM_SCHEME, springs="implicit", solver="dilu", disp_max=2e-3),
    "implicit_1e-3": dict(LFDEM_SCHEME, springs="implicit", solver="dilu", disp_max=1e-3),
    "midpoint_2e-3": dict(LFDEM_SCHEME, springs="midpoint", solver="dilu", disp_max=2e-3),
    # ... and the engine's defaults since issue 11 (also at tolerance 3e-4)
    "implicit_2e-3_pcg_1e-3_c0.03": dict(springs="implicit", solver="pcg", disp_max=2e-3,
                                         solver_tol=1e-3, solver_reduction=0.03),
    "implicit_2e-3_pcg_3e-4": dict(springs="implicit", solver="pcg", disp_max=2e-3,
                                   solver_tol=3e-4, solver_reduction=0.03),
    "implicit_2e-3_pcg_1e-3": dict(springs="implicit", solver="pcg", disp_max=2e-3,
                                   solver_tol=1e-3, solver_reduction=1.0),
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


def summarise(runs: list[dict], cases, variants, transient: float, block: float) -> None:
    """Print, per case and variant, the mean of all seeds' block means and the standard error
    of the seed means (independent runs; block means of one run are correlated), then each
    variant's difference from the first in combined sigma."""
    for case in cases:
        stats = {}
        for variant in variants:
            rs = [r for r in runs if r["case"] == case and r["variant"] == variant]
            if not rs:
                print(f"{case} {variant}: no runs")
                continue
            per_seed = [block_means(np.array(r["rows"])[:, 0], np.array(r["rows"])[:, 1:],
                                    transient, block) for r in rs]
            mean = np.concatenate(per_seed).mean(axis=0)
            seed_means = np.array([b.mean(axis=0) for b in per_seed])
            err = seed_means.std(axis=0, ddof=1) / np.sqrt(len(rs)) if len(rs) > 1 else (
                np.full(len(FIELDS), np.nan))
            stats[variant] = (mean, err)
            cpu = sum(r["cpu"] for r in rs) / sum(r["rows"][-1][0] for r in rs)
            steps = sum(r["steps"] for r in rs) / sum(r["rows"][-1][0] for r in rs)
            print(f"{case} {variant:14s} seeds {sorted(r['seed'] for r in rs)} kn={rs[0]['kn']:.0f} "
                  + "  ".join(f"{f}={m:.4g}+-{e:.2g}" for f, m, e in zip(FIELDS, mean, err))
                  + f"  steps/strain={steps:.0f}  cpu_s/strain={cpu:.1f}", flush=True)
        if variants[0] not in stats:
            continue
        m0, e0 = stats[variants[0]]
        for variant in [v for v in variants[1:] if v in stats]:
            m1, e1 = stats[variant]
            z = (m1 - m0) / np.hypot(e0, e1)
            print(f"{case} {variant} - {variants[0]} [combined sigma]: " + "  ".join(
                f"{f}={v:+.2f}" for f, v in zip(FIELDS, z)))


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
    ap.add_argument("--from-json", nargs="+", metavar="FILE",
                    help="summarise the runs saved by earlier --json calls instead of running")
    args = ap.parse_args()
    cases = args.cases.split(",")
    seeds = [int(s) for s in args.seeds.split(",")]
    variants = args.variants.split(",")
    if args.from_json:
        runs = [r for f in args.from_json for r in json.loads(Path(f).read_text())["runs"]]
        runs = [r for r in runs if r["case"] in cases and r["variant"] in variants]
    else:
        jobs = [(c, v, s, args.n, args.strain) for c in cases for s in seeds for v in variants]
        with ProcessPoolExecutor(args.jobs) as pool:
            runs = list(pool.map(one_run, *zip(*jobs)))
    if args.json and not args.from_json:
        with open(args.json, "w") as fh:
            json.dump({"args": vars(args), "runs": runs}, fh)
    print(f"N = {args.n}, strain {args.strain}, transient {args.transient}, "
          f"blocks of {args.block}; errors from the seed means")
    summarise(runs, cases, variants, args.transient, args.block)


if __name__ == "__main__":
    main()
