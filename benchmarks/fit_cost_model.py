"""Refit the scheduler's cost model (``simulation.cost``) to the runs of a finished tier.

Usage: python benchmarks/fit_cost_model.py [RESULTS_DIR] [--overhead 10]

Reads every ``RESULTS_DIR/benchmarks/simulate/case~*/phi~*/seed~*.tsv`` (Snakemake's job
benchmark: wall ``s`` and ``cpu_time`` [s]) with its run file ``RESULTS_DIR/runs/...nc``
(``n_particles``, ``run_strain``, ``n_steps_total``) and prints, per phi, the CPU per particle
and strain; then the constants of ``polysusp.analysis.campaign.run_seconds``
(``overhead_s + N * strain * steps_per_strain * seconds_per_particle_step``):
seconds_per_particle_step = median of (cpu - overhead) / (N * steps) over all runs, and
steps_per_strain = the largest steps per strain of any run (the dense runs), so that the
model bounds the dense runs and overestimates the dilute ones; and the ratio model/measured
per run. CPU seconds, not wall: they do not depend on how many jobs shared the machine.
"""

from __future__ import annotations

import argparse
import csv
from collections import defaultdict
from pathlib import Path

import numpy as np
import xarray as xr

from polysusp.analysis.campaign import run_seconds


def runs(results: Path) -> list[dict]:
    """One dict per simulate job that has both a benchmark file and a run file."""
    out = []
    for tsv in sorted((results / "benchmarks" / "simulate").glob("case~*/phi~*/seed~*.tsv")):
        nc = results / "runs" / tsv.relative_to(results / "benchmarks" / "simulate")
        nc = nc.with_suffix(".nc")
        if not nc.exists():
            continue
        with tsv.open() as fh:
            row = list(csv.DictReader(fh, delimiter="\t"))[-1]
        with xr.open_dataset(nc) as ds:
            a = ds.attrs
            out.append({"run": str(nc.relative_to(results / "runs")), "phi": float(a["phi"]),
                        "N": int(a["n_particles"]), "strain": float(a["run_strain"]),
                        "steps": int(a["n_steps_total"]), "cpu": float(row["cpu_time"]),
                        "wall": float(row["s"])})
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", nargs="?", default="results")
    ap.add_argument("--overhead", type=float, default=10.0, help="overhead_s to keep [s]")
    args = ap.parse_args()
    rs = runs(Path(args.results))
    if not rs:
        raise SystemExit(f"fit_cost_model: no finished simulate jobs under {args.results}")
    by_phi = defaultdict(list)
    for r in rs:
        by_phi[r["phi"]].append(r)
    print(f"{len(rs)} runs; CPU {sum(r['cpu'] for r in rs) / 3600:.2f} core-hours, "
          f"job wall {sum(r['wall'] for r in rs) / 3600:.2f} h")
    print("phi    runs  CPU s/(particle strain)  steps/strain  CPU s")
    for phi in sorted(by_phi):
        g = by_phi[phi]
        cps = [r["cpu"] / (r["N"] * r["strain"]) for r in g]
        sps = [r["steps"] / r["strain"] for r in g]
        print(f"{phi:.2f}  {len(g):5d}  {np.median(cps):.2e} ({min(cps):.1e}-{max(cps):.1e})"
              f"  {np.median(sps):7.0f}  {sum(r['cpu'] for r in g):7.0f}")
    spps = float(np.median([max(r["cpu"] - args.overhead, 0.0) / (r["N"] * r["steps"])
                            for r in rs]))
    steps = float(max(r["steps"] / r["strain"] for r in rs))
    cost = {"overhead_s": args.overhead, "seconds_per_particle_step": spps,
            "steps_per_strain": steps}
    model = [run_seconds(r["N"], r["strain"], cost) for r in rs]
    ratio = np.array(model) / np.array([r["cpu"] for r in rs])
    print(f"fit: overhead_s {args.overhead:g}, seconds_per_particle_step {spps:.2e}, "
          f"steps_per_strain {steps:.0f}")
    print(f"model/measured CPU per run: min {ratio.min():.2f}, median {np.median(ratio):.2f}, "
          f"max {ratio.max():.2f}; model total {sum(model) / 3600:.2f} core-hours")


if __name__ == "__main__":
    main()
