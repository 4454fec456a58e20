"""CPU of Snakemake's own process through a tier, for two or more revisions of the workflow.

Usage: python benchmarks/snakemake_overhead.py REV [REV ...] [--configfile config/smoke.yaml]
       [--jobs 2] [--keep DIR] [--args "SNAKEMAKE OPTIONS" ...]

For each git revision (of this repository), one after the other in this invocation: a fresh
clone at that revision in a temporary folder, then ``python -m snakemake -j<jobs> --configfile
<configfile>`` run there with this interpreter (the installed polysusp does the jobs' work, so
the runs are the same physics for every revision; only the workflow differs). While it runs,
the main Snakemake process's own CPU (utime + stime of /proc/<pid>/stat, not its children) is
sampled every 0.2 s; the process tree's CPU comes from ``getrusage(RUSAGE_CHILDREN)`` after it
ends, the runs' from the run files' ``cpu_seconds``. Prints one line per revision: wall [s],
Snakemake's own CPU [s] and its share of a core, process-tree CPU [s], run-file CPU [s].

With ``--args``, every revision runs once per option string given (``""`` for none), e.g.
``--args "" "--max-jobs-per-timespan 100000/1h"`` to measure Snakemake's job rate limiter.

Needs a quiet machine: wall time includes any other load; the CPU columns do not.
"""

from __future__ import annotations

import argparse
import glob
import itertools
import os
import resource
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
TICK = os.sysconf("SC_CLK_TCK")


def own_cpu(pid: int) -> float | None:
    """utime + stime [s] of process ``pid`` alone (None once it is gone)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return None
    return (int(fields[11]) + int(fields[12])) / TICK


def run_files_cpu(results: Path) -> float:
    import xarray as xr

    total = 0.0
    for path in glob.glob(str(results / "runs" / "case~*" / "phi~*" / "seed~*.nc")):
        with xr.open_dataset(path) as ds:
            total += float(ds.attrs.get("cpu_seconds", float("nan")))
    return total


def measure(rev: str, configfile: str, jobs: int, clone: Path, extra: str = "") -> dict:
    subprocess.run(["git", "clone", "-q", "--no-hardlinks", str(REPO), str(clone)], check=True)
    subprocess.run(["git", "-C", str(clone), "checkout", "-q", rev], check=True)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    proc = subprocess.Popen([sys.executable, "-m", "snakemake", f"-j{jobs}", "--nocolor",
                             *shlex.split(extra), "--configfile", configfile], cwd=clone,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    last = 0.0
    while proc.poll() is None:
        sample = own_cpu(proc.pid)
        last = sample if sample is not None else last
        time.sleep(0.2)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    tree = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"rev": rev, "args": extra, "rc": proc.returncode, "wall": wall, "own": last,
            "tree": tree, "runs": run_files_cpu(clone / "results")}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("revs", nargs="+", help="git revisions to compare (e.g. HEAD~1 HEAD)")
    ap.add_argument("--configfile", default="config/smoke.yaml")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", type=Path, default=None, help="keep the clones in this folder")
    ap.add_argument("--args", nargs="+", default=[""],
                    help="Snakemake options, one string per variant (default: none)")
    args = ap.parse_args(argv)
    os.environ["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"
    with tempfile.TemporaryDirectory(prefix="smk_overhead_") as tmp:
        folder = args.keep or Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        print(f"{'revision':>12} {'options':>40} {'rc':>3} {'wall s':>8} {'snakemake s':>12}"
              f" {'of a core':>10} {'tree s':>8} {'run files s':>12}")
        for i, (rev, extra) in enumerate(itertools.product(args.revs, args.args)):
            clone = folder / f"{i}_{rev.replace('/', '_')}"
            m = measure(rev, args.configfile, args.jobs, clone, extra)
            print(f"{m['rev']:>12} {m['args']:>40} {m['rc']:>3} {m['wall']:8.1f} {m['own']:12.1f}"
                  f" {m['own'] / m['wall']:10.1%} {m['tree']:8.1f} {m['runs']:12.1f}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
