"""Rule `simulate` on tiny inputs: run files, logs, benchmarks, radius sources, reruns."""

import numpy as np
import pytest
import xarray as xr

from .conftest import REPO, TINY_PSD, run_snakemake

pytestmark = pytest.mark.workflow

CONFIG = {
    "psd": {**TINY_PSD, "cases": {"normal": [0.10], "lognormal": [0.30]}},
    "simulation": {"n_particles": 20, "strain": 0.05, "transient": 0.02, "seeds": [3],
                   "snapshots": 1},
    "campaign": {"groups": [{"name": "tiny", "mono": True, "normal": {"alpha": [0.10]},
                             "phi": [0.40]}]},
}
RUNS = [f"results/runs/case~{c}/phi~0.40/seed~3.nc" for c in ("mono", "normal_a0.10")]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("simulate")
    run_snakemake(tmp, CONFIG, RUNS)
    return tmp


def test_run_files_carry_the_job(workdir):
    for path in RUNS:
        with xr.open_dataset(workdir / path) as ds:
            assert ds.attrs["seed"] == 3
            assert ds.attrs["phi"] == pytest.approx(0.40)
            assert ds.sizes["particle"] == 20
            assert float(ds["strain"][-1]) == pytest.approx(0.05)
            assert ds.attrs["transient"] == pytest.approx(0.02)
            assert np.all(np.isfinite(ds["eta_r"].values)) and float(ds["eta_r"][-1]) > 1
        case = path.split("case~")[1].split("/")[0]
        assert (workdir / f"results/logs/simulate/case~{case}/phi~0.40/seed~3.log").exists()
        assert (workdir / f"results/benchmarks/simulate/case~{case}/phi~0.40/seed~3.tsv").exists()


def test_radii_come_from_the_psd_stage(workdir):
    for case in ("normal_a0.10",):
        with xr.open_dataset(workdir / f"results/psd/{case}_N20.nc") as psd, \
                xr.open_dataset(workdir / f"results/runs/case~{case}/phi~0.40/seed~3.nc") as run:
            np.testing.assert_allclose(np.sort(run["radius"].values), np.sort(psd["radius"].values))
    with xr.open_dataset(workdir / RUNS[0]) as run:
        np.testing.assert_array_equal(run["radius"].values, 1.0)


def test_up_to_date_then_params_change_reruns(workdir):
    proc = run_snakemake(workdir, CONFIG, RUNS, extra_args=["-n"])
    assert "Nothing to be done" in proc.stdout + proc.stderr
    longer = {**CONFIG, "simulation": {**CONFIG["simulation"], "strain": 0.06}}
    proc = run_snakemake(workdir, longer, RUNS, extra_args=["-n"])
    out = proc.stdout + proc.stderr
    assert "simulate" in out and "params" in out.lower()
    assert "mem_mb=" in out and "runtime=" in out


def test_run_outside_campaign_is_refused(workdir):
    proc = run_snakemake(workdir, CONFIG, ["results/runs/case~mono/phi~0.45/seed~3.nc"],
                         extra_args=["-n"], check=False)
    assert proc.returncode != 0
    assert "not in the campaign" in proc.stdout + proc.stderr


def test_runs_depend_on_one_digest_of_their_sources(workdir):
    digest = workdir / "results/sources/sim+psd+errors+cli+stats.sha256"
    names = [line.split("  ")[1] for line in digest.read_text().splitlines()]
    assert "src/polysusp/sim/engine.py" in names and "src/polysusp/case.py" in names
    assert "src/polysusp/stats.py" in names and not any("analysis" in n for n in names)


def test_a_source_edit_reruns_the_runs_through_its_digest(tmp_path):
    import shutil

    repo = tmp_path / "repo"  # a copy of the repository, whose sources the test may edit
    shutil.copytree(REPO, repo, ignore=lambda d, names: [
        n for n in names if n in (".git", ".venv", "results", ".snakemake", "tests", "__pycache__")])
    work = tmp_path / "work"
    work.mkdir()
    runs = RUNS[:1]
    run_snakemake(work, CONFIG, runs, snakefile=repo / "Snakefile")
    engine = repo / "src/polysusp/sim/engine.py"
    engine.touch()  # newer, same contents: nothing to redo
    out = run_snakemake(work, CONFIG, runs, ["-n"], snakefile=repo / "Snakefile").stdout
    assert "Nothing to be done" in out
    engine.write_text(engine.read_text() + "\n# edited\n")
    out = run_snakemake(work, CONFIG, runs, ["-n"], snakefile=repo / "Snakefile").stdout
    assert "rule source_digest" in out and "rule simulate" in out
