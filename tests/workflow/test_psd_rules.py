"""Rule-level tests of the size-distribution stage: psd_sample, psd_equivalent, table1,
table2, fig_psd_pdf, fig_psd_hist, and config validation. Outputs are opened and checked."""

from __future__ import annotations

import csv

import numpy as np
import pytest
import xarray as xr

from polysusp.psd import distribution, equivalent_bidisperse
from polysusp.psd.cases import case_seed

from .conftest import TINY_PSD, run_snakemake

pytestmark = pytest.mark.workflow

CONFIG = {"tier": "smoke", "psd": TINY_PSD}
# a case requested by name with its own particle number is built on demand
TARGETS = ["psd", "table1", "table2", "fig_psd_pdf", "fig_psd_hist", "results/psd/normal_a0.10_N300.nc"]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("psd_stage")
    run_snakemake(tmp, CONFIG, TARGETS)
    return tmp


@pytest.mark.parametrize("case", ["normal_a0.20", "lognormal_a0.20", "lognormal_a0.30"])
def test_sample_files(workdir, case):
    with xr.open_dataset(workdir / "results" / "psd" / f"{case}.nc") as ds:
        r = ds.radius.values
        a = ds.attrs
        assert ds.radius.dims == ("particle",) and r.shape == (200,)
        assert ds.radius.attrs["units"] == "<a>"
        assert a["case"] == case and a["n_particles"] == 200 and a["candidates"] == 20
        assert a["seed"] == case_seed(2018, case)
        assert 0 <= a["candidate_index"] < 20 and a["fit_error"] > 0
        assert r.max() / r.min() <= 4.0 + 1e-12
        assert np.allclose(r * 100, np.rint(r * 100))
        d = distribution(a["family"], a["alpha_target"])
        assert a["skewness_target"] == pytest.approx(d.skewness)
        assert a["alpha"] == pytest.approx(r.std() / r.mean())
    log = workdir / "results" / "logs" / "psd" / f"{case}.log"
    assert case in log.read_text()


@pytest.mark.parametrize("case", ["normal_a0.20", "lognormal_a0.30"])
def test_equivalent_files(workdir, case):
    with xr.open_dataset(workdir / "results" / "psd" / f"eqbi_{case}.nc") as ds:
        r = ds.radius.values
        a = ds.attrs
        family, alpha = case.split("_a")
        d = distribution(family, float(alpha))
        eq = equivalent_bidisperse(d.alpha, d.skewness)
        assert a["case"] == f"eqbi_{case}" and a["source"] == "analytic"
        assert r.shape == (200,) and r.mean() == pytest.approx(1.0, abs=1e-12)
        assert len(np.unique(r)) == 2 and r.max() / r.min() == pytest.approx(eq["delta"])
        assert a["zeta_target"] == pytest.approx(eq["zeta"])
        assert abs(a["zeta"] - eq["zeta"]) < 0.01                 # closest integer count of 200


def test_table2(workdir):
    with open(workdir / "results" / "tables" / "table2.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 6                                        # 2 families x 3 alphas
    by = {(r["family"], float(r["alpha"])): r for r in rows}
    ln3 = by[("lognormal", 0.3)]
    assert float(ln3["S"]) == pytest.approx(0.93, abs=0.01)
    assert float(ln3["delta"]) == pytest.approx(1.82, abs=0.01)
    assert float(ln3["zeta"]) == pytest.approx(0.71, abs=0.01)
    assert ln3["sampled"] == "1" and ln3["n_particles"] == "200"
    with xr.open_dataset(workdir / "results" / "psd" / "lognormal_a0.30.nc") as ds:
        assert float(ln3["alpha_sampled"]) == pytest.approx(ds.attrs["alpha"], abs=1e-6)
    assert by[("normal", 0.1)]["sampled"] == "0" and by[("normal", 0.1)]["delta_sampled"] == ""
    tex = (workdir / "results" / "tables" / "table2.tex").read_text()
    assert tex.startswith(r"\begin{tabular}") and tex.rstrip().endswith(r"\end{tabular}")
    assert "$1.82$" in tex and tex.count(r"\\") == 2 + 3 + 2


def test_table1(workdir):
    tex = (workdir / "results" / "tables" / "table1.tex").read_text()
    assert r"(e^{\sigma^2}+2)\sqrt{e^{\sigma^2}-1}" in tex
    # numeric part: log-normal sigma at alpha = 0.3 is sqrt(ln 1.09)
    assert f"${np.sqrt(np.log(1.09)):.4f}$" in tex


@pytest.mark.parametrize("name", ["psd_pdf", "psd_hist"])
def test_figures(workdir, name):
    from matplotlib.image import imread

    pdf = workdir / "results" / "figures" / f"{name}.pdf"
    png = workdir / "results" / "figures" / f"{name}.png"
    assert pdf.read_bytes().startswith(b"%PDF") and b"CreationDate" not in pdf.read_bytes()
    img = imread(png)
    assert img.shape[1] > 1000 and img.shape[0] > 400           # 300 dpi, two panels
    assert img[..., :3].std() > 0.05                            # not blank


def test_case_by_name_with_particle_number(workdir):
    with xr.open_dataset(workdir / "results" / "psd" / "normal_a0.10_N300.nc") as ds:
        assert ds.sizes["particle"] == 300 and ds.attrs["case"] == "normal_a0.10_N300"


def test_alpha_too_large_fails_with_one_line(tmp_path):
    proc = run_snakemake(tmp_path, CONFIG, ["results/psd/normal_a0.30.nc"], check=False)
    assert proc.returncode != 0
    assert "too large for the normal family" in proc.stderr
    assert "too large" in (tmp_path / "results" / "logs" / "psd" / "normal_a0.30.log").read_text()


@pytest.mark.parametrize("config,key", [
    ({"psd": {"candidatse": 3}}, "psd.candidatse"),
    ({"tier": "huge"}, "tier"),
    ({"psd": {"cases": {"normal": [0.5]}}}, "psd.cases.normal[0]"),
])
def test_config_errors(tmp_path, config, key):
    proc = run_snakemake(tmp_path, config, ["table1"], extra_args=["--dry-run"], check=False)
    assert proc.returncode == 2
    lines = [ln for ln in proc.stderr.splitlines() if "config error" in ln]
    assert len(lines) == 1 and key in lines[0]
    assert "Traceback" not in proc.stderr
