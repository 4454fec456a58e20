"""The same engine work in two or more Python environments, side by side (CPU s per strain).

Usage: python benchmarks/bench_envs.py PYTHON_A PYTHON_B [...] [--rounds 3] [--case ref500]
       [--transient 0.2] [--measure 0.3]

Each PYTHON is an interpreter with polysusp installed, for example this venv's and a second
venv with another numba (`python -m venv /tmp/old && /tmp/old/bin/pip install -e .
"numba==0.61.2" "numpy<2.3"`). The rounds alternate the environments, each round in a rotated
order (A, B; B, A; ...), so that a change in the machine's speed during the benchmark falls on
all of them; each environment has its own numba cache. Each round is one process of
benchmarks/bench_engine.py on ``--case`` with the engine's defaults (implicit springs,
disp_max 2e-3, solver tolerance 1e-3): CPU s per strain of the steps after ``--transient``,
numba's compilation excluded. Printed per environment: numba, llvmlite and numpy versions, the
median and the least CPU s per strain (noise on a shared machine only adds time) with their
ratios to the first environment, and eta_r at the end (the same work: its digits agree if the
environments compute the same trajectory). The processor and the load average are printed
before and after.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from polysusp.sim.output import machine_attrs

HERE = Path(__file__).resolve().parent
VERSIONS = ("import numba, llvmlite, numpy; "
            "print(numba.__version__, llvmlite.__version__, numpy.__version__)")


def one_round(python: str, args, cache_dir: str) -> dict:
    """One bench_engine.py process: its result row as a dict of strings. ``cache_dir``: this
    environment's own numba cache (NUMBA_CACHE_DIR), as two numba versions must not share one."""
    cmd = [python, str(HERE / "bench_engine.py"), "--cases", args.case,
           "--transient", str(args.transient), "--measure", str(args.measure),
           "--springs", "implicit", "--disp-max", "2e-3", "--tol", "1e-3"]
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    out = subprocess.run(cmd, capture_output=True, text=True, check=True,
                         env=env).stdout.splitlines()
    head, row = ([c.strip() for c in line.split("|")] for line in out[:2])
    return dict(zip(head, row))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("pythons", nargs="+", help="interpreters, each with polysusp installed")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--case", default="ref500", help="a case of bench_engine.py")
    ap.add_argument("--transient", type=float, default=0.2)
    ap.add_argument("--measure", type=float, default=0.3)
    args = ap.parse_args()
    for py in args.pythons:
        if not os.access(py, os.X_OK):
            sys.exit(f"error: {py} is not an executable interpreter")
    versions = {py: subprocess.run([py, "-c", VERSIONS], capture_output=True, text=True,
                                   check=True).stdout.split() for py in args.pythons}
    print(f"processor {machine_attrs()['cpu_model']}; load before {os.getloadavg()[0]:.2f}; "
          f"case {args.case}, "
          f"transient {args.transient}, measured {args.measure} strain, {args.rounds} rounds")
    cpu: dict[str, list[float]] = {py: [] for py in args.pythons}
    cache_root = tempfile.mkdtemp(prefix="bench_envs_numba_")
    eta: dict[str, str] = {}
    for k in range(args.rounds):
        n = len(args.pythons)
        for i in [(k + j) % n for j in range(n)]:   # rotated: no environment always goes first
            py = args.pythons[i]
            r = one_round(py, args, os.path.join(cache_root, str(i)))
            cpu[py].append(float(r["cpu_s_per_strain"]))
            eta[py] = r["eta_r"]
            print(f"round {k + 1}: {py}: {float(r['cpu_s_per_strain']):.2f} CPU s/strain, "
                  f"eta_r {r['eta_r']}", flush=True)
    base = statistics.median(cpu[args.pythons[0]])
    least = min(cpu[args.pythons[0]])
    print("python | numba | llvmlite | numpy | median CPU s/strain | ratio to first | "
          "least CPU s/strain | ratio to first | eta_r")
    for py in args.pythons:
        med, low = statistics.median(cpu[py]), min(cpu[py])
        print(f"{py} | {' | '.join(versions[py])} | {med:.2f} | {med / base:.3f} | {low:.2f} | "
              f"{low / least:.3f} | {eta[py]}")
    print(f"load after {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
