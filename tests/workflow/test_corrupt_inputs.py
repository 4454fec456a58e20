"""A truncated or garbled file in results/ (issue 16): the job that reads it stops with one
line naming the file, what is wrong and how to regenerate it; no traceback, and nothing is
built from it. Run files are synthetic (polysusp.analysis.synthetic), as in
test_aggregate_fit_rules.py."""

import pytest

from polysusp.analysis.synthetic import write_synthetic_campaign

from .conftest import TINY_PSD, run_snakemake

pytestmark = pytest.mark.workflow

CONFIG = {
    "psd": TINY_PSD,
    "simulation": {"n_particles": 24, "strain": 4.0, "transient": 1.0, "seeds": [1]},
    "campaign": {
        "groups": [
            {"name": "collapse", "mono": True, "bidisperse": {"delta": [2], "zeta": [0.65]},
             "phi": [0.50, 0.55, 0.60]},
        ],
        "claims": {"deltas": [2]},
    },
}
RUN = "results/runs/case~mono/phi~0.55/seed~1.nc"
RHEOLOGY = "results/datasets/rheology.nc"
FITS = "results/fits/maron_pierce.csv"


def _damage(path, how):
    data = path.read_bytes()
    if how == "truncated":
        path.write_bytes(data[: len(data) // 3])
    else:
        path.write_bytes(data[:16] + bytes(255 - b for b in data[16:]))


def _one_error_line(proc, path):
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "Traceback" not in out, out[-3000:]
    lines = {ln.strip() for ln in out.splitlines() if ln.strip().startswith("polysusp: error:")}
    assert len(lines) == 1, out[-3000:]
    line = lines.pop()
    assert path in line and "truncated or not a netCDF file" in line
    assert f"rm {path}" in line and "snakemake again" in line
    return line


@pytest.mark.parametrize("how", ["truncated", "garbled"])
def test_damaged_run_file_stops_aggregation(tmp_path, how):
    write_synthetic_campaign(CONFIG, tmp_path, noise=0.05)
    _damage(tmp_path / RUN, how)
    proc = run_snakemake(tmp_path, CONFIG, [RHEOLOGY], check=False)
    _one_error_line(proc, RUN)
    assert not (tmp_path / RHEOLOGY).exists()
    # the remedy the line gives: delete it; here the run file is rewritten by hand (a real
    # rerun would simulate it), then the dataset builds
    (tmp_path / RUN).unlink()
    write_synthetic_campaign(CONFIG, tmp_path, noise=0.05)
    run_snakemake(tmp_path, CONFIG, [RHEOLOGY])


def test_damaged_dataset_stops_fits(tmp_path):
    write_synthetic_campaign(CONFIG, tmp_path, noise=0.05)
    run_snakemake(tmp_path, CONFIG, [RHEOLOGY])
    _damage(tmp_path / RHEOLOGY, "truncated")
    proc = run_snakemake(tmp_path, CONFIG, [FITS], check=False)
    _one_error_line(proc, RHEOLOGY)
    assert not (tmp_path / FITS).exists()


def test_damaged_radius_file_stops_equivalent(tmp_path):
    radii, eqbi = "results/psd/normal_a0.20.nc", "results/psd/eqbi_normal_a0.20.nc"
    run_snakemake(tmp_path, CONFIG, [radii])
    _damage(tmp_path / radii, "garbled")
    proc = run_snakemake(tmp_path, CONFIG, [eqbi], check=False)
    _one_error_line(proc, radii)
    assert not (tmp_path / eqbi).exists()
