"""Speed of the size-distribution sampler (polysusp.psd.sample_psd), one core.

Usage: python benchmarks/bench_psd_sampling.py [--candidates 10000] [--n 1000] [--repeat 3]

Prints the wall time of the whole best-of-candidates sampling per case (draw, round,
histogram, fit, keep the best), and the paper's "fraction of radii within 0.4..1.6" of the
kept samples at the largest alpha of each family.
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

from polysusp.psd import sample_psd

CASES = (("normal", 0.05), ("normal", 0.2), ("lognormal", 0.2), ("lognormal", 0.3))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--candidates", type=int, default=10_000)
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    sample_psd("normal", 0.1, n=50, candidates=5)  # warm-up (imports, scipy)
    print(f"candidates={args.candidates} n={args.n} (best of {args.repeat} runs)")
    for family, alpha in CASES:
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            ds = sample_psd(family, alpha, n=args.n, candidates=args.candidates, seed=2018)
            times.append(time.perf_counter() - t0)
        a = ds.attrs
        print(f"{family:9s} alpha={alpha:.2f}: {min(times):6.2f} s  "
              f"({1e9 * min(times) / (args.candidates * args.n):5.1f} ns/radius)  "
              f"kept #{a['candidate_index']}: alpha={a['alpha']:.4f} S={a['skewness']:+.3f} "
              f"a_max/a_min={a['size_ratio']:.2f} in[0.4,1.6]={100 * a['fraction_in_0.4_1.6']:.1f}%")


if __name__ == "__main__":
    main()
