"""Rule-level test of paper.smk: the manuscript is built with latexmk from synthetic datasets,
the claims table of polysusp.analysis, stand-in figure files and the smoke-tier campaign; the
PDF must contain every caption (pdftotext) and the LaTeX log no undefined reference or
missing file. Skipped when TeX Live is not installed (README: the apt line)."""

from __future__ import annotations

import re
import shutil
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pytest
import xarray as xr

from polysusp.analysis.claims import claims_table, write_claims
from polysusp.figures import latex

from .conftest import REPO, TINY_PSD, run_snakemake
from .test_figure_rules import FIGURES, place_datasets

pytestmark = [pytest.mark.workflow,
              pytest.mark.skipif(shutil.which("latexmk") is None or
                                 shutil.which("pdftotext") is None,
                                 reason="TeX Live (latexmk) or poppler-utils not installed")]

RULES = ["paper", "paper_snippets", "table_phi_m", "table1", "table2", "psd_sample"]
CONFIG = {"tier": "smoke", "psd": TINY_PSD}


def smoke_jobs():
    """The smoke tier's job list (config.yaml with smoke.yaml on top), from the campaign code."""
    import yaml

    from polysusp.analysis.campaign import expand_campaign

    def merge(a, b):
        out = dict(a)
        for k, v in b.items():
            out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
        return out

    cfg = {}
    for name in ("config", "smoke"):
        cfg = merge(cfg, yaml.safe_load((REPO / "config" / f"{name}.yaml").read_text()))
    return expand_campaign(cfg)


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("paper_stage")
    rheo = place_datasets(tmp)
    tables = tmp / "results" / "tables"
    with xr.open_dataset(tmp / "results" / "fits" / "maron_pierce.nc") as fits:
        rows = claims_table(rheo, fits.load())
    write_claims(rows, str(tables / "claims.csv"), str(tables / "claims.tex"))
    fig_dir = tmp / "results" / "figures"
    fig_dir.mkdir(parents=True)
    fig, ax = plt.subplots(figsize=(2, 1.5))
    ax.plot([0, 1], [0, 1])
    for name in FIGURES + ["psd_pdf", "psd_hist"]:  # stand-ins: the figures have own tests
        fig.savefig(fig_dir / f"{name}.pdf")
        fig.savefig(fig_dir / f"{name}.png")
    plt.close(fig)
    run_snakemake(tmp, CONFIG, ["paper"], extra_args=["--allowed-rules", *RULES, "--nocolor"])
    return tmp


def test_pdf_has_every_caption(workdir):
    pdf = workdir / "results" / "paper" / "paper.pdf"
    assert pdf.read_bytes().startswith(b"%PDF-")
    assert latex.missing_captions(REPO / "paper" / "paper.tex", pdf) == []
    text = subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout
    assert "Reproduction scorecard" in text


def test_log_is_clean(workdir):
    log = (workdir / "results" / "paper" / "build" / "paper.log").read_text(errors="replace")
    assert latex.log_problems(log) == []
    assert "undefined" not in log.lower().replace("undefined references", "")


def test_numbers_come_from_the_campaign(workdir):
    params = (workdir / "results" / "paper" / "generated" / "parameters.tex").read_text()
    assert re.search(r"\\newcommand\{\\Tier\}\{smoke\}", params)
    ns = [str(n) for n in sorted({j.n_particles for j in smoke_jobs()})]
    expected = ns[0] if len(ns) == 1 else ", ".join(ns[:-1]) + " and " + ns[-1]
    assert f"\\newcommand{{\\NParticles}}{{{expected}}}" in params
    assert re.search(r"\\newcommand\{\\Mu\}\{0\.2\}", params)
    score = (workdir / "results" / "paper" / "generated" / "scorecard.tex").read_text()
    n = int(re.search(r"\\ClaimsTotal\}\{(\d+)\}", score).group(1))
    assert n == len((workdir / "results" / "tables" / "claims.csv").read_text()
                    .strip().splitlines()) - 1


@pytest.fixture(scope="module")
def smoke_run(tmp_path_factory):
    """The whole smoke tier, simulations included, up to the paper (a few CPU minutes)."""
    tmp = tmp_path_factory.mktemp("smoke_paper")
    run_snakemake(tmp, {"tier": "smoke"}, ["paper", "figures"])
    return tmp


@pytest.mark.slow
def test_smoke_tier_paper_pdf(smoke_run):
    """End to end on the smoke tier: every caption in the PDF, a clean LaTeX log, every
    figure file, and the scorecard counts equal to the claims table's verdicts."""
    pdf = smoke_run / "results" / "paper" / "paper.pdf"
    assert latex.missing_captions(REPO / "paper" / "paper.tex", pdf) == []
    log = (smoke_run / "results" / "paper" / "build" / "paper.log").read_text(errors="replace")
    assert latex.log_problems(log) == []
    for name in FIGURES + ["psd_pdf", "psd_hist"]:
        assert (smoke_run / "results" / "figures" / f"{name}.png").stat().st_size > 20_000
    rows = (smoke_run / "results" / "tables" / "claims.csv").read_text().strip().splitlines()
    score = (smoke_run / "results" / "paper" / "generated" / "scorecard.tex").read_text()
    assert f"\\newcommand{{\\ClaimsTotal}}{{{len(rows) - 1}}}" in score


@pytest.mark.slow
def test_smoke_tier_report(smoke_run):
    run_snakemake(smoke_run, {"tier": "smoke"}, ["paper", "figures"],
                  extra_args=["--report", "results/report.html"])
    html = (smoke_run / "results" / "report.html").read_text(errors="replace")
    assert all(f"Figure {n}." in html for n in ("1", "2", "3", "4", "5", "7", "9", "10"))
