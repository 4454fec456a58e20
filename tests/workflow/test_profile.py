"""The local workflow profile (profiles/default/config.yaml): read by plain `snakemake`, and
its long rate-limiter span does not keep a finished Snakemake alive."""

from __future__ import annotations

import subprocess
import sys
import time

import yaml

from .conftest import REPO, SNAKEFILE

PROFILE = REPO / "profiles" / "default" / "config.yaml"


def test_every_key_of_the_local_profile_is_commented():
    lines = PROFILE.read_text().splitlines()
    keys = [i for i, line in enumerate(lines) if line and not line.startswith(("#", " "))]
    assert set(yaml.safe_load(PROFILE.read_text())) >= {"max-jobs-per-timespan", "rerun-incomplete"}
    for i in keys:
        assert lines[i - 1].startswith("#"), f"profile key without a comment: {lines[i]}"


def test_plain_snakemake_reads_the_local_profile(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "snakemake", "--snakefile", str(SNAKEFILE),
                           "--directory", str(tmp_path), "-n", "--nocolor", "psd",
                           "--configfile", str(REPO / "config" / "smoke.yaml")],
                          capture_output=True, text=True, timeout=300, check=False)
    out = proc.stdout + proc.stderr
    assert "workflow specific profile profiles/default" in out, out[-2000:]


def test_snakemake_exits_at_once_after_its_last_job(tmp_path):
    """The profile spaces the rate limiter's timers 10 s apart; without the hooks that stop
    them the process would stay up to 10 s after its last job."""
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(SNAKEFILE), "--directory",
           str(tmp_path), "--cores", "1", "--nocolor", "results/sources/stats.sha256",
           "--configfile", str(REPO / "config" / "smoke.yaml")]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    finished = None
    for line in proc.stderr:
        if "steps (100%) done" in line:
            finished = time.monotonic()
    proc.wait(timeout=300)
    assert proc.returncode == 0
    assert finished is not None
    assert time.monotonic() - finished < 5.0
    assert (tmp_path / "results" / "sources" / "stats.sha256").is_file()
