"""A simulate job killed with SIGKILL and rerun by Snakemake resumes from its checkpoint and
ends with the same run file as an uninterrupted job (issue 7, "Faults"), but for what the
run cost (polysusp.sim.output.TIMING_ATTRS: the seconds of both attempts, 2 attempts)."""

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr
import yaml

from polysusp.sim.output import without_timing

from .conftest import REPO, SNAKEFILE, run_snakemake

pytestmark = pytest.mark.workflow

CONFIG = {
    "simulation": {"n_particles": 50, "strain": 4.0, "transient": 0.5, "seeds": [1],
                   "snapshots": 1, "checkpoint_every": 0.3},
    "campaign": {"groups": [{"name": "kill", "mono": True, "phi": [0.50]}]},
}
RUN = "results/runs/case~mono/phi~0.50/seed~1.nc"
SERIES = ("strain", "eta_r", "N1", "N2", "Pi", "max_overlap", "contact_number", "dt")


def _start(workdir):
    cfg = workdir / "test-config.yaml"
    cfg.write_text(yaml.safe_dump(CONFIG, sort_keys=False))
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(SNAKEFILE), "--directory",
           str(workdir), "--cores", "1", "--nocolor", RUN, "--configfile",
           str(REPO / "config" / "smoke.yaml"), str(cfg)]
    return subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)


def test_sigkill_then_rerun_incomplete_gives_identical_run_file(tmp_path):
    ref_dir, kill_dir = tmp_path / "ref", tmp_path / "kill"
    ref_dir.mkdir()
    kill_dir.mkdir()
    run_snakemake(ref_dir, CONFIG, [RUN], cores=1)
    proc = _start(kill_dir)
    ckpt = kill_dir / (RUN + ".ckpt")
    deadline = time.time() + 600
    while time.time() < deadline and not ckpt.exists() and proc.poll() is None:
        time.sleep(0.05)
    if proc.poll() is not None:
        pytest.skip("the job finished before it could be killed (machine too fast)")
    time.sleep(0.2)  # let the run go past the checkpoint
    os.killpg(proc.pid, signal.SIGKILL)  # snakemake and the simulation die at once
    proc.wait()
    if (kill_dir / RUN).exists():
        pytest.skip("the job finished before it could be killed (machine too fast)")
    assert ckpt.exists()
    # a killed Snakemake leaves its lock: what a user does after a crash
    run_snakemake(kill_dir, CONFIG, [RUN], cores=1, extra_args=["--unlock"])
    run_snakemake(kill_dir, CONFIG, [RUN], cores=1, extra_args=["--rerun-incomplete"])
    log = (kill_dir / "results/logs/simulate/case~mono/phi~0.50/seed~1.log").read_text()
    assert "resum" in log.lower(), log[-2000:]
    # the final checkpoint kept by --keep-checkpoint is removed when Snakemake succeeds
    assert not ckpt.exists() and not (ref_dir / (RUN + ".ckpt")).exists()
    with xr.open_dataset(ref_dir / RUN) as a, xr.open_dataset(kill_dir / RUN) as b:
        for name in SERIES:
            np.testing.assert_array_equal(a[name].values, b[name].values, err_msg=name)
        np.testing.assert_array_equal(a["stress_hyd"].values, b["stress_hyd"].values)
        assert a.attrs["n_attempts"] == 1 and b.attrs["n_attempts"] == 2
        assert a.attrs["cpu_seconds"] > 0 and b.attrs["cpu_seconds"] > 0
        a, b = without_timing(a), without_timing(b)
        for ds in (a, b):  # another engineer may commit between the two jobs
            ds.attrs.pop("git_commit")
        assert a.identical(b)
