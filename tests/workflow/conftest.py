"""Rule-level test helpers: run the repository's Snakefile in a temporary directory.

``run_snakemake(tmp_path, config, targets)`` writes ``config`` (a dict) to
``tmp_path/test-config.yaml`` and runs ``snakemake --snakefile <repo>/Snakefile --directory
tmp_path targets --configfile config/<base>.yaml test-config.yaml``: the test's config is
applied on top of the ``base`` tier (smoke by default; None for config/config.yaml alone),
which is itself applied on top of config/config.yaml.
Outputs land in ``tmp_path/results/``. Returns the CompletedProcess (stdout, stderr captured);
``check=True`` (default) fails the test with the log tail when Snakemake fails.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]
SNAKEFILE = REPO / "Snakefile"

#: a tiny size-distribution section shared by the rule tests (seconds, not minutes)
TINY_PSD = {
    "n_particles": 200,
    "candidates": 20,
    "cases": {"normal": [0.20], "lognormal": [0.20, 0.30]},
    "table_alphas": [0.10, 0.20, 0.30],
    "pdf_alphas": {"normal": [0.1, 0.2], "lognormal": [0.2, 0.3]},
    "hist_alpha": 0.2,
}


def run_snakemake(tmp_path, config: dict, targets: list[str], extra_args: list[str] | None = None,
                  check: bool = True, cores: int = 2, base: str | None = "smoke",
                  snakefile: Path = SNAKEFILE) -> subprocess.CompletedProcess:
    """Run Snakemake on ``targets`` in ``tmp_path`` with ``config`` on top of the default tier
    (``snakefile``: the repository's, or a copy of the repository)."""
    tmp_path = Path(tmp_path)
    cfg = tmp_path / "test-config.yaml"
    cfg.write_text(yaml.safe_dump(config, sort_keys=False))
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(snakefile),
           "--directory", str(tmp_path), "--cores", str(cores), "--nocolor",
           *(extra_args or []), *targets, "--configfile",
           *([str(Path(snakefile).parent / "config" / f"{base}.yaml")] if base else []),
           str(cfg)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=900, check=False)
    if check and proc.returncode != 0:
        tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-40:])
        pytest.fail(f"snakemake failed ({proc.returncode}):\n{tail}")
    return proc


@pytest.fixture
def snakemake_runner():
    """The :func:`run_snakemake` function, for tests that prefer a fixture."""
    return run_snakemake
