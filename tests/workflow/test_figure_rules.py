"""Rule-level tests of figures.smk: every figure rule on tiny synthetic datasets (exactly the
docs/design.md schema) placed at the dataset paths of a temporary directory; outputs opened
and checked, the figure notes logged, and `snakemake --report` with every figure caption.
(Byte-for-byte determinism of plot() is tested in tests/figures.)"""

from __future__ import annotations

import pytest

from polysusp.analysis import synthetic

from .conftest import run_snakemake

pytestmark = pytest.mark.workflow

FIGURES = ["illustration", "eta_zeta", "bidisperse_rheology", "pair_distribution", "collapse",
           "collapse_poly", "poly_rheology", "particle_stress"]
#: the figure rules, and the rule that builds figure 1's dataset from the two run files
RULES = [f"fig_{name}" for name in FIGURES] + ["aggregate_illustration"]
ALLOWED = [*RULES, "source_digest"]  # the rules' package sources enter as one digest file
CONFIG = {"tier": "smoke"}


def place_datasets(root):
    """Synthetic rheology, particle stress, pair distribution, fits, claims and the two run
    files of figure 1 (the smoke campaign's normal_a0.20 pair at phi 0.60, seed 1), from which
    the rule aggregate_illustration builds illustration.nc."""
    d = root / "results"
    for sub in ("datasets", "fits", "tables"):
        (d / sub).mkdir(parents=True, exist_ok=True)
    rheo = synthetic.rheology(missing=[("bi_d4_z0.85", 0.6)])
    rheo.to_netcdf(d / "datasets" / "rheology.nc")
    synthetic.maron_pierce(rheo).to_netcdf(d / "fits" / "maron_pierce.nc")
    synthetic.particle_stress(n=300).to_netcdf(d / "datasets" / "particle_stress.nc")
    synthetic.pair_distribution(zetas=(0.15, 0.35, 0.5, 0.65), nbin=24).to_netcdf(
        d / "datasets" / "pair_distribution.nc")
    synthetic.claims().to_csv(d / "tables" / "claims.csv", index=False)
    for case, seed in (("normal_a0.20", 0), ("eqbi_normal_a0.20", 1)):
        path = d / "runs" / f"case~{case}" / "phi~0.60" / "seed~1.nc"
        path.parent.mkdir(parents=True, exist_ok=True)
        synthetic.run_dataset(case, 0.6, seed, n_particles=150).to_netcdf(path)
    return rheo


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("figures_stage")
    place_datasets(tmp)
    run_snakemake(tmp, CONFIG, RULES, extra_args=["--allowed-rules", *ALLOWED, "--nocolor"])
    return tmp


@pytest.mark.parametrize("name", FIGURES)
def test_figure_files(workdir, name):
    pdf = (workdir / "results" / "figures" / f"{name}.pdf").read_bytes()
    png = (workdir / "results" / "figures" / f"{name}.png").read_bytes()
    assert pdf.startswith(b"%PDF-") and pdf.rstrip().endswith(b"%%EOF")
    assert png.startswith(b"\x89PNG\r\n\x1a\n")
    assert len(pdf) > 8_000 and len(png) > 30_000
    log = (workdir / "results" / "logs" / "figures" / f"{name}.log").read_text()
    assert f"wrote results/figures/{name}.pdf" in log


def test_illustration_dataset_is_built_from_the_two_run_files(workdir):
    log = (workdir / "results" / "logs" / "aggregate" / "illustration.log").read_text()
    assert "normal_a0.20 and eqbi_normal_a0.20 at phi = 0.6, seed 1" in log


def test_missing_data_is_noted_in_log(workdir):
    log = (workdir / "results" / "logs" / "figures" / "pair_distribution.log").read_text()
    assert "note: no pair distribution for delta = 2 at zeta = 0.85" in log


def test_report_has_every_figure_caption(workdir):
    run_snakemake(workdir, CONFIG, RULES, extra_args=["--allowed-rules", *ALLOWED, "--report",
                                                      "results/report.html", "--nocolor"])
    html = (workdir / "results" / "report.html").read_text(errors="replace")
    for number in ("1", "2", "3", "4", "5", "7", "9", "10"):
        assert f"Figure {number}." in html
