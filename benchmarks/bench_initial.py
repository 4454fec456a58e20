"""Benchmark: wall time of polysusp.sim.initial.random_configuration.

Usage: python benchmarks/bench_initial.py [--seeds 3] [--large]

Cases: monodisperse at phi 0.60 and 0.62, bidisperse 1:1.4 equal volumes at 0.60,
bidisperse 1:2 and 1:4 with zeta = 0.65 and log-normal radii (sigma 0.3) at 0.62, each at N = 250, 500, 1000 (and 2000 with
--large). Prints the median wall time over seeds, the inflation finally kept, the number of
FIRE iterations and the smallest relative gap (r - a_i - a_j)/(a_i + a_j) at the true radii.
A first tiny call compiles the numba kernels (cache=True) and is not timed.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from polysusp.errors import UserError
from polysusp.sim.initial import random_configuration
from polysusp.sim.neighbours import cell_list_pairs


def bidisperse(delta: float, zeta: float, n: int) -> np.ndarray:
    n_l = round(n * zeta / (zeta + (1 - zeta) * delta**3))
    a = np.r_[np.ones(n - n_l), np.full(n_l, delta)]
    return a / a.mean()


def lognormal(sigma: float, n: int) -> np.ndarray:
    """Log-normal radii (log-standard deviation sigma, fixed draw), mean radius 1."""
    a = np.exp(np.random.default_rng(12345).normal(0.0, sigma, n))
    return a / a.mean()


def min_gap(x, a, L) -> float:
    pi, pj = cell_list_pairs(x, a, L, L, L, 0.0, 0.0, 0.5)
    d = x[pj] - x[pi]
    d -= L * np.round(d / L)
    s = a[pi] + a[pj]
    return float(np.min((np.linalg.norm(d, axis=1) - s) / s)) if pi.size else np.inf


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--large", action="store_true", help="also N = 2000")
    args = p.parse_args()
    random_configuration(np.ones(30), 0.5, 0)  # compile
    sizes = (250, 500, 1000, 2000) if args.large else (250, 500, 1000)
    cases = [
        ("mono", lambda n: np.ones(n), 0.60),
        ("mono", lambda n: np.ones(n), 0.62),
        ("bi1.4_z0.5", lambda n: bidisperse(1.4, 0.5, n), 0.60),
        ("bi2_z0.65", lambda n: bidisperse(2.0, 0.65, n), 0.62),
        ("bi4_z0.65", lambda n: bidisperse(4.0, 0.65, n), 0.62),
        ("logn_s0.3", lambda n: lognormal(0.3, n), 0.62),
    ]
    print(
        f"{'case':>11} {'phi':>5} {'N':>5} {'median s':>9} {'max s':>7} {'ok':>4} "
        f"{'inflation':>9} {'FIRE it':>8} {'min gap':>9}"
    )
    for name, make, phi in cases:
        for n in sizes:
            a = make(n)
            times, infl, its, gaps, ok = [], [], [], [], 0
            for seed in range(args.seeds):
                info = {}
                t0 = time.perf_counter()
                try:
                    x, box = random_configuration(a, phi, seed, info=info)
                except UserError:
                    times.append(time.perf_counter() - t0)
                    continue
                times.append(time.perf_counter() - t0)
                ok += 1
                infl.append(info["inflation"])
                its.append(sum(info["iterations"]))
                gaps.append(min_gap(x, a, box[0]))
            print(
                f"{name:>11} {phi:>5.2f} {n:>5} {np.median(times):>9.2f} {max(times):>7.2f} "
                f"{ok:>2}/{args.seeds} {min(infl, default=np.nan):>9.4f} "
                f"{int(np.median(its)) if its else 0:>8} {min(gaps, default=np.nan):>9.2e}",
                flush=True,
            )


if __name__ == "__main__":
    main()
