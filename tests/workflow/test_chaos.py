"""The whole workflow killed at random moments ends with the same bytes (issue 16).

A reference directory runs the tier uninterrupted. A second directory runs it, and the whole
``snakemake`` process group (Snakemake, its job scripts, the simulations) is killed with
SIGKILL at a seeded random moment, five times in a row; after each kill what a user does
after a crash follows: ``snakemake --unlock``, then ``snakemake --rerun-incomplete`` (which is
the run killed next). The last run is allowed to finish. Every output under ``results/``
(run files, size distributions, datasets, fits, tables, figures, the paper) must then be
byte-identical to the reference; logs and Snakemake's benchmark timings are not outputs. The
run files and rheology.nc record what each run cost (polysusp.sim.output.TIMING_ATTRS: CPU and
wall seconds, attempts), which differs from run to run: those netCDF files must be identical
once it is removed (polysusp.sim.output.without_timing), and nothing else may differ.

The fast version (CI) runs a reduced smoke tier (7 runs, N = 50, 0.3 strain); the full one
the whole smoke tier (``POLYSUSP_CHAOS_FULL=1 python -m pytest tests/workflow/test_chaos.py``).
``POLYSUSP_CHAOS_SEED`` changes the kill moments.
"""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import xarray as xr
import yaml

from polysusp.sim.output import TIMING_ATTRS, without_timing

from .conftest import REPO, SNAKEFILE

pytestmark = pytest.mark.workflow

KILLS = 5
SEED = int(os.environ.get("POLYSUSP_CHAOS_SEED", "2026"))
#: not outputs: per-job logs and wall-clock benchmark tables
NOT_OUTPUTS = ("logs", "benchmarks")

#: the reduced smoke tier: every stage of the DAG (psd, simulate, aggregate, fit, claims,
#: tables, figures, paper) with 7 short runs
REDUCED = {
    "psd": {"candidates": 50, "cases": {"normal": [0.20], "lognormal": [0.30]}},
    "simulation": {"strain": 0.3, "transient": 0.1,
                   "checkpoint_every": 1.0},
    "campaign": {
        "groups": [
            {"name": "eta_vs_zeta", "mono": True,
             "bidisperse": {"delta": [2], "zeta": [0.65]}, "phi": [0.55]},
            {"name": "polydisperse", "normal": {"alpha": [0.20]}, "equivalent": True,
             "phi": [0.55]},
            {"name": "collapse", "mono": True, "bidisperse": {"delta": [2], "zeta": [0.65]},
             "phi": [0.50, 0.55, 0.58]},
        ],
        "particle_stress": {"phi": 0.55},
        "pair_distribution": {"delta": 2, "phi": 0.55},
        "claims": {"phi": 0.55, "deltas": [2]},
    },
}


def _command(workdir: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "snakemake", "--snakefile", str(SNAKEFILE), "--directory",
            str(workdir), "--cores", "2", "--nocolor", *extra, "--configfile",
            str(REPO / "config" / "smoke.yaml"), str(workdir / "test-config.yaml")]


def _prepare(workdir: Path, config: dict) -> None:
    workdir.mkdir(parents=True)
    (workdir / "test-config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))


def _run(workdir: Path, *extra: str, timeout: float = 1800) -> subprocess.CompletedProcess:
    proc = subprocess.run(_command(workdir, *extra), capture_output=True, text=True,
                          timeout=timeout, check=False)
    if proc.returncode != 0:
        tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-40:])
        pytest.fail(f"snakemake {' '.join(extra)} failed ({proc.returncode}):\n{tail}")
    return proc


def _run_and_kill(workdir: Path, after: float, *extra: str) -> bool:
    """Start Snakemake in its own process group, SIGKILL the group after ``after`` seconds.
    True if it was killed, False if it had already finished by then."""
    log = open(workdir / "chaos.log", "a")  # noqa: SIM115 (closed below)
    try:
        proc = subprocess.Popen(_command(workdir, *extra), stdout=log, stderr=log,
                                start_new_session=True)
        try:
            proc.wait(timeout=after)
            return False
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)  # Snakemake and every job die at once
            proc.wait()
            return True
    finally:
        log.close()


def _outputs(workdir: Path) -> dict[str, bytes]:
    root = workdir / "results"
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and p.relative_to(root).parts[0] not in NOT_OUTPUTS}


def _same_but_timing(a: Path, b: Path) -> bool:
    """Whether netCDF files ``a`` and ``b`` differ only in TIMING_ATTRS (and do carry them)."""
    if a.suffix != ".nc":
        return False
    x, y = xr.load_dataset(a), xr.load_dataset(b)
    timed = any(n in x.attrs or n in x.variables for n in TIMING_ATTRS)
    return timed and without_timing(x).identical(without_timing(y))


def chaos(tmp_path: Path, config: dict, kills: int = KILLS, seed: int = SEED,
          shrink: bool = False) -> dict:
    """Reference run, then ``kills`` SIGKILLs at random moments and a final run; returns
    what happened (kill moments, how many actually killed a run). ``shrink``: the i-th
    moment is drawn from a window 1/(i+1) as long, so that later kills still land while
    less work is left (measured on the whole smoke tier: with fixed windows only 2 of 5
    landed)."""
    ref, hit = tmp_path / "ref", tmp_path / "chaos"
    _prepare(ref, config)
    _prepare(hit, config)
    t0 = time.monotonic()
    _run(ref)
    duration = time.monotonic() - t0
    rng = random.Random(seed)
    moments, killed = [], 0
    for i in range(kills):
        # anywhere from the DAG build to most of what is left of a full run
        after = rng.uniform(0.05, 0.8) * duration / (i + 1 if shrink else 1)
        extra = () if i == 0 else ("--rerun-incomplete",)
        moments.append(round(after, 1))
        killed += _run_and_kill(hit, after, *extra)
        _run(hit, "--unlock")
    _run(hit, "--rerun-incomplete")
    a, b = _outputs(ref), _outputs(hit)
    assert sorted(a) == sorted(b), f"different files: {sorted(set(a) ^ set(b))}"
    differ = [name for name in a if a[name] != b[name]
              and not _same_but_timing(ref / "results" / name, hit / "results" / name)]
    assert not differ, f"outputs differ after {killed} kills at {moments} s: {differ}"
    leftovers = [p for p in (hit / "results").rglob("*") if p.name.endswith((".ckpt", ".tmp"))]
    assert not leftovers, f"left behind: {leftovers}"
    return {"duration": duration, "moments": moments, "killed": killed, "files": len(a)}


def test_chaos_reduced_smoke_tier(tmp_path):
    report = chaos(tmp_path, REDUCED)
    print(f"chaos, reduced smoke tier: {report}")  # shown with pytest -s
    assert report["files"] > 30
    # the moments are spread over the run: at least one kill must land in a running DAG
    assert report["killed"] >= 1, report


@pytest.mark.slow
@pytest.mark.skipif(os.environ.get("POLYSUSP_CHAOS_FULL") != "1",
                    reason="the whole smoke tier killed five times takes about three smoke "
                           "tiers; run it with POLYSUSP_CHAOS_FULL=1")
def test_chaos_smoke_tier(tmp_path):
    report = chaos(tmp_path, {}, shrink=True)
    print(f"chaos, smoke tier: {report}")  # shown with pytest -s
    assert report["killed"] >= 3, report
