"""The same engine work in two or more Python environments, side by side (CPU s per strain).

Usage: python benchmarks/bench_envs.py PYTHON_A PYTHON_B [...] [--rounds 3] [--case ref500]
       [--transient 0.2] [--measure 0.3]

Each PYTHON is an interpreter with polysusp installed, for example this venv's and a second
venv with another numba (`python -m venv /tmp/old && /tmp/old/bin/pip install -e .
"numba==0.61.2"`). The rounds alternate the environments (A, B, A, B, ...), so that a change in
the machine's speed during the benchmark falls on both. Each round is one process of
benchmarks/bench_engine.py on ``--case`` with the engine's defaults (implicit springs,
disp_max 2e-3, solver tolerance 1e-3): CPU s per strain of the steps after ``--transient``,
numba's compilation excluded. Printed per environment: numba, llvmlite and numpy versions, the
median CPU s per strain, its ratio to the first environment, and eta_r at the end (the same
work: its digits agree if the environments compute the same trajectory). The processor and the
load average are printed before and after.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
from pathlib import Path

from polysusp.sim.output import machine_attrs

HERE = Path(__file__).resolve().parent
VERSIONS = ("import numba, llvmlite, numpy; "
            "print(numba.__version__, llvmlite.__version__, numpy.__version__)")


def one_round(python: str, args) -> dict:
    """One bench_engine.py process: its result row as a dict of strings."""
    cmd = [python, str(HERE / "bench_engine.py"), "--cases", args.case,
           "--transient", str(args.transient), "--measure", str(args.measure),
           "--springs", "implicit", "--disp-max", "2e-3", "--tol", "1e-3"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.splitlines()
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
    eta: dict[str, str] = {}
    for k in range(args.rounds):
        for py in args.pythons:
            r = one_round(py, args)
            cpu[py].append(float(r["cpu_s_per_strain"]))
            eta[py] = r["eta_r"]
            print(f"round {k + 1}: {py}: {float(r['cpu_s_per_strain']):.2f} CPU s/strain, "
                  f"eta_r {r['eta_r']}", flush=True)
    base = statistics.median(cpu[args.pythons[0]])
    print("python | numba | llvmlite | numpy | median CPU s/strain | ratio to first | eta_r")
    for py in args.pythons:
        med = statistics.median(cpu[py])
        print(f"{py} | {' | '.join(versions[py])} | {med:.2f} | {med / base:.3f} | {eta[py]}")
    print(f"load after {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
