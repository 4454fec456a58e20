"""Refit the scheduler's cost model (``simulation.cost``) to the runs of a finished tier.

Usage: python benchmarks/fit_cost_model.py [RESULTS_DIR] [--overhead 10] [--startup 2]

Source: the run files ``RESULTS_DIR/runs/case~*/phi~*/seed~*.nc`` alone, their attributes
``cpu_seconds`` (CPU time of the run's process, start-up included, summed over the attempts of
a resumed run; written by ``polysusp.sim.run``), ``wall_seconds``, ``n_attempts``,
``n_particles``, ``run_strain`` and ``n_steps_total``. Not Snakemake's benchmark ``cpu_time``,
which misses the CPU a job spends after its last poll (40.1 CPU s by ``/usr/bin/time`` showed
as 33.4 s), nor anything else: run files without ``cpu_seconds`` (written before it was
recorded, or resumed from such a checkpoint: NaN) are left out, and if none has it the script
stops with a one-line error. (rheology.nc carries the same seconds per run but not the steps.)

Prints, per phi, the CPU per particle and strain; then the constants of
``polysusp.analysis.campaign.run_seconds``
(``overhead_s + N * strain * steps_per_strain * seconds_per_particle_step``):
seconds_per_particle_step = median of (cpu - startup * n_attempts) / (N * steps) over the runs
(``--startup``: CPU seconds of one process's start-up, interpreter, imports and compilation,
about 1.9 s measured), steps_per_strain = the largest steps per strain of any run (the dense
runs), so that the model bounds the dense runs and overestimates the dilute ones; overhead_s
is kept at ``--overhead`` (a per-run margin for the scheduler, not fitted); and the ratio
model/measured per run. CPU seconds, not wall: they do not depend on how many jobs shared the
machine. ``cpu_seconds`` misses the process's exit after the run file is written (about 0.5
CPU s) and the CPU of an interrupted attempt after its last checkpoint.
"""

from __future__ import annotations

import argparse
import math
from collections import defaultdict
from pathlib import Path

import numpy as np
import xarray as xr

from polysusp.analysis.campaign import run_seconds


def runs(results: Path) -> tuple[list[dict], int]:
    """One dict per run file that records its ``cpu_seconds``, and how many run files do not."""
    out, missing = [], 0
    for nc in sorted((results / "runs").glob("case~*/phi~*/seed~*.nc")):
        with xr.open_dataset(nc) as ds:
            a = dict(ds.attrs)
        cpu = float(a.get("cpu_seconds", math.nan))
        if not math.isfinite(cpu):
            missing += 1
            continue
        out.append({"run": str(nc.relative_to(results / "runs")), "phi": float(a["phi"]),
                    "N": int(a["n_particles"]), "strain": float(a["run_strain"]),
                    "steps": int(a["n_steps_total"]), "cpu": cpu,
                    "wall": float(a.get("wall_seconds", math.nan)),
                    "attempts": int(a.get("n_attempts", 1))})
    return out, missing


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", nargs="?", default="results")
    ap.add_argument("--overhead", type=float, default=10.0, help="overhead_s to keep [s]")
    ap.add_argument("--startup", type=float, default=2.0,
                    help="CPU seconds of one process's start-up, taken off each attempt [s]")
    args = ap.parse_args()
    rs, missing = runs(Path(args.results))
    rs = [r for r in rs if r["strain"] > 0 and r["steps"] > 0]
    if not rs:
        raise SystemExit(f"fit_cost_model: no run file under {Path(args.results) / 'runs'} "
                         f"records cpu_seconds ({missing} without it); rerun the tier's "
                         "simulations with this version of polysusp")
    by_phi = defaultdict(list)
    for r in rs:
        by_phi[r["phi"]].append(r)
    wall = [r["wall"] for r in rs if math.isfinite(r["wall"])]
    print(f"{len(rs)} runs ({missing} run files without cpu_seconds left out, "
          f"{sum(r['attempts'] > 1 for r in rs)} resumed); CPU "
          f"{sum(r['cpu'] for r in rs) / 3600:.2f} core-hours, process wall "
          f"{sum(wall) / 3600:.2f} h")
    print("phi    runs  CPU s/(particle strain)  steps/strain  CPU s")
    for phi in sorted(by_phi):
        g = by_phi[phi]
        cps = [r["cpu"] / (r["N"] * r["strain"]) for r in g]
        sps = [r["steps"] / r["strain"] for r in g]
        print(f"{phi:.2f}  {len(g):5d}  {np.median(cps):.2e} ({min(cps):.1e}-{max(cps):.1e})"
              f"  {np.median(sps):7.0f}  {sum(r['cpu'] for r in g):7.0f}")
    spps = float(np.median([max(r["cpu"] - args.startup * r["attempts"], 0.0)
                            / (r["N"] * r["steps"]) for r in rs]))
    steps = float(max(r["steps"] / r["strain"] for r in rs))
    cost = {"overhead_s": args.overhead, "seconds_per_particle_step": spps,
            "steps_per_strain": steps}
    model = [run_seconds(r["N"], r["strain"], cost) for r in rs]
    ratio = np.array(model) / np.array([r["cpu"] for r in rs])
    print(f"fit: overhead_s {args.overhead:g}, seconds_per_particle_step {spps:.2e}, "
          f"steps_per_strain {steps:.0f} (start-up {args.startup:g} CPU s per attempt)")
    print(f"model/measured CPU per run: min {ratio.min():.2f}, median {np.median(ratio):.2f}, "
          f"max {ratio.max():.2f}; model total {sum(model) / 3600:.2f} core-hours")


if __name__ == "__main__":
    main()
