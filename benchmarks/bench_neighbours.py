"""Benchmark: milliseconds per Lees-Edwards cell-list build (polysusp.sim.neighbours).

Usage: python benchmarks/bench_neighbours.py [--repeat 50] [--init]

At N = 250, 500, 1000, 2000 and phi = 0.58, monodisperse and bidisperse 1:2 and 1:4 with
65 % of the solid volume in the large spheres (zeta = 0.65), skin 0.3,
xi_max = 0.5, at a non-zero Lees-Edwards offset. Positions are uniform random (the pair
search cost depends on the density, not on overlaps) unless --init is given, which uses
polysusp.sim.initial.random_configuration. Compares with the O(N^2) search.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from polysusp.sim.box import box_length, le_offset
from polysusp.sim.neighbours import brute_force_pairs, candidate_pairs


def radii(kind: str, n: int) -> np.ndarray:
    """Monodisperse, or bidisperse 1:delta with a fraction zeta = 0.65 of the solid volume in
    the large spheres (mean radius 1)."""
    if kind == "mono":
        return np.ones(n)
    zeta, delta = 0.65, {"bi2": 2.0, "bi4": 4.0}[kind]
    n_l = round(n * zeta / (zeta + (1 - zeta) * delta**3))
    a = np.r_[np.ones(n - n_l), np.full(n_l, delta)]
    return a / a.mean()


def timeit(fn, repeat: int) -> float:
    fn()  # compile / warm up
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        t.append(time.perf_counter() - t0)
    return 1e3 * float(np.min(t))  # best of: the machine is shared


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=50)
    p.add_argument("--init", action="store_true", help="use random_configuration positions")
    args = p.parse_args()
    phi, skin = 0.58, 0.3
    print(f"phi={phi} skin={skin} xi_max=0.5; best-of-{args.repeat} ms per build")
    print(f"{'case':>6} {'N':>6} {'pairs':>8} {'pairs/N':>8} {'cell ms':>9} {'O(N^2) ms':>10}")
    for kind in ("mono", "bi2", "bi4"):
        for n in (250, 500, 1000, 2000):
            a = radii(kind, n)
            if args.init:
                from polysusp.sim.initial import random_configuration

                x, box = random_configuration(a, phi, seed=1)
            else:
                L = box_length(a, phi)
                box = (L, L, L)
                x = np.random.default_rng(1).random((n, 3)) * L
            s = le_offset(0.37, box[0], box[1])
            pi, _ = candidate_pairs(x, a, box, s, skin)
            t_cell = timeit(
                lambda x=x, a=a, box=box, s=s: candidate_pairs(x, a, box, s, skin), args.repeat
            )
            t_bf = timeit(
                lambda x=x, a=a, box=box, s=s: brute_force_pairs(x, a, *box, s, 0.5, skin),
                max(3, args.repeat // 10),
            )
            print(f"{kind:>6} {n:>6} {pi.size:>8} {pi.size / n:>8.1f} {t_cell:>9.3f} {t_bf:>10.3f}")


if __name__ == "__main__":
    main()
