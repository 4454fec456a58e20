"""numba-parallel solver: wall time per step of one large run with 1 and T threads.

Shears a bidisperse 1:1.4 suspension (N, phi = 0.55, kn = 2000) to ``--warm`` strain, then
times ``--steps`` steps from the same state with threads = 1 and threads = T (the two
engines start from one ``get_state``). Needs otherwise idle cores to mean anything.
Usage: python benchmarks/bench_threads.py [--n 1000] [--threads 2] [--steps 100]
"""

from __future__ import annotations

import argparse
import time

from polysusp.psd import bidisperse_radii
from polysusp.sim.engine import Engine
from polysusp.sim.initial import random_configuration
from polysusp.sim.params import LFDEM_SCHEME, ModelParams


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--warm", type=float, default=0.1)
    args = ap.parse_args()
    p = ModelParams(mu=0.2, kn=2000.0, kt=1000.0, **LFDEM_SCHEME)
    a, _ = bidisperse_radii(1.4, 0.5, args.n)
    x, box = random_configuration(a, 0.55, 1)
    e = Engine(x, a, box, p)
    while e.strain < args.warm:
        e.step()
    state = e.get_state()
    times = {}
    for threads in (1, args.threads, 1, args.threads):
        eng = Engine.from_state(state, p, threads=threads)
        for _ in range(3):  # compile / warm caches
            eng.step()
        t = time.perf_counter()
        for _ in range(args.steps):
            eng.step()
        times.setdefault(threads, []).append(1e3 * (time.perf_counter() - t) / args.steps)
    one, many = min(times[1]), min(times[args.threads])
    print(f"N={args.n}: {one:.2f} ms/step with 1 thread, {many:.2f} ms/step with "
          f"{args.threads} threads: speed-up {one / many:.2f}x")


if __name__ == "__main__":
    main()
