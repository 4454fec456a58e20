"""What a short run from an LF_DEM start costs, start-up included: baseline revisions against the working tree.

Usage:
    python benchmarks/bench_start.py [--baseline d3a0e98 ...] [--rounds 3] [--strain 0.3]
        [--workdir DIR] [--json FILE]

The start is the one LF_DEM's own speed was measured on (docs/simulator.md, "Speed"):
bidisperse delta = 2, zeta = 0.65, N = 500, phi = 0.58, written in LF_DEM format by the
working tree (``bench_precision.make_start``), run with LF_DEM's reference stiffness
(``--kn 2000 --kt 1000 --no-kn-tune``) and otherwise each revision's defaults. Per round,
every revision runs, one after the other, in a child process selected by PYTHONPATH (the
baselines ``git archive``d as in ``bench_precision.py``):

- ``start-up``: ``polysusp simulate --init-config START --strain 0`` (imports, numba cache,
  reading the start, one stress evaluation, writing the run file);
- ``run``: the same with ``--strain S`` (start-up included, as a user pays it).

CPU is the child's own (user + system from wait4), numba caches warm (one untimed run per
revision first). Prints the median of the rounds per revision and its ratio to the working
tree, the CPU model and the load average.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from bench_precision import (POLYSUSP, REPO, baseline_tree, child_cpu, cpu_model,  # noqa: E402
                             make_start, revision_env)

CASE = "lfdem_start"  # bench_precision.CASES: delta 2, zeta 0.65, N = 500, phi = 0.58
LFDEM_STIFFNESS = ("--kn", "2000", "--kt", "1000", "--no-kn-tune")


def simulate_cpu(pythonpath: Path, conf: Path, strain: float, out: Path) -> float:
    """CPU [s] of one ``polysusp simulate --init-config`` process of the revision on ``pythonpath``."""
    return child_cpu([*POLYSUSP, "simulate", "--init-config", str(conf), "--strain",
                      f"{strain:g}", *LFDEM_STIFFNESS, "--no-progress", "-o", str(out)],
                     revision_env(pythonpath))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", nargs="+", default=["d3a0e98"],
                    help="git revisions to compare against")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--strain", type=float, default=0.3, help="strain of the timed run")
    ap.add_argument("--workdir", help="keep the start and run files here (default: a temp dir)")
    ap.add_argument("--json", help="write all numbers to this file")
    args = ap.parse_args()
    if args.rounds < 1 or not args.strain > 0:
        ap.error("--rounds must be >= 1 and --strain > 0")

    with tempfile.TemporaryDirectory() as tmp:
        work = Path(args.workdir or tmp)
        work.mkdir(parents=True, exist_ok=True)
        trees = {"working tree": REPO / "src"}
        for rev in args.baseline:
            trees[rev] = baseline_tree(rev, work / f"base_{rev}")
        conf, _ = make_start(CASE, work, revision_env(REPO / "src"))
        for name, path in trees.items():  # numba caches of every tree, untimed
            simulate_cpu(path, conf, 0.02, work / "warm.nc")
        cpu = {name: {"start-up": [], "run": []} for name in trees}
        for r in range(args.rounds):
            for name, path in trees.items():
                cpu[name]["start-up"].append(simulate_cpu(path, conf, 0.0, work / "s0.nc"))
                cpu[name]["run"].append(simulate_cpu(path, conf, args.strain, work / "s.nc"))
            print(f"round {r + 1}: " + ", ".join(
                f"{n} {c['start-up'][-1]:.2f} + run {c['run'][-1]:.2f}" for n, c in cpu.items()),
                flush=True)

    load = os.getloadavg()
    print(f"\nCPU: {cpu_model()}; load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    print(f"LF_DEM start ({CASE}), {args.strain:g} strain, median of {args.rounds} rounds [CPU s]")
    new = {k: statistics.median(v) for k, v in cpu["working tree"].items()}
    print(f"{'revision':>14} {'start-up':>9} {'run':>8} {'run / working tree':>19}")
    for name, c in cpu.items():
        med = {k: statistics.median(v) for k, v in c.items()}
        print(f"{name:>14} {med['start-up']:9.2f} {med['run']:8.2f} "
              f"{med['run'] / new['run']:19.3f}")
    if args.json:
        Path(args.json).write_text(json.dumps({"cpu_model": cpu_model(), "load": load,
                                               "strain": args.strain, "cpu": cpu}, indent=1))


if __name__ == "__main__":
    main()
