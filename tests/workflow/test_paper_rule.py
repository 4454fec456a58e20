"""Rule-level test of paper.smk: the manuscript is built with Typst (the typst package, no TeX)
from synthetic datasets, the claims table of polysusp.analysis, stand-in figure files and the
smoke-tier campaign; the PDF's text (pypdf) must contain every caption and no raw markup, the
numbers must come from the campaign, the bytes must not depend on when it is built, and the
LaTeX tables must still be written for LaTeX users. Runs everywhere: every tool is a pip
dependency of polysusp."""

from __future__ import annotations

import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pytest
import xarray as xr

from polysusp.analysis.claims import claims_table, write_claims
from polysusp.figures import typeset

from .conftest import REPO, TINY_PSD, run_snakemake
from .test_figure_rules import FIGURES, place_datasets

pytestmark = [pytest.mark.workflow]
SOURCE = REPO / "paper" / "paper.typ"
INPUTS = {"figures": "/results/figures", "tables": "/results/tables",
          "generated": "/results/paper/generated"}

RULES = ["paper", "paper_snippets", "paper_tables", "table_phi_m", "table1", "table2",
         "psd_sample", "source_digest"]  # source_digest: the rules' package sources as one file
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


def place_predictions(root):
    """The prediction table of rule phi_m_predicted for the smoke tier's polydisperse cases
    (made-up phi_m: predicted 0.002 above the fit), written by polysusp.predict.validate, and
    its claims-table rows: what rule paper_snippets reads (figures import nothing of predict)."""
    import pandas as pd

    from polysusp.case import POLY_FAMILIES, Case
    from polysusp.predict import validate

    cases = sorted({j.case for j in smoke_jobs() if Case.parse(j.case).family in POLY_FAMILIES})
    df = pd.DataFrame([{**dict.fromkeys(validate.COLUMNS + validate.EXTRA, float("nan")),
                        "case": c, "predicted": 0.652, "predicted_err": 0.003,
                        "simulated": 0.650, "simulated_err": 0.004, "status": "ok"}
                       for c in cases], columns=list(validate.COLUMNS + validate.EXTRA))
    validate.write_table(df, root / "results" / "fits" / "phi_m_predicted.csv")
    return cases, validate.predicted_claims(df)


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("paper_stage")
    rheo = place_datasets(tmp)
    tables = tmp / "results" / "tables"
    _, predicted = place_predictions(tmp)
    with xr.open_dataset(tmp / "results" / "fits" / "maron_pierce.nc") as fits:
        rows = claims_table(rheo, fits.load(), extra=predicted)
    write_claims(rows, str(tables / "claims.csv"), str(tables / "claims.tex"))
    fig_dir = tmp / "results" / "figures"
    fig_dir.mkdir(parents=True)
    fig, ax = plt.subplots(figsize=(2, 1.5))
    ax.plot([0, 1], [0, 1])
    # stand-ins: the figures have their own tests
    for name in FIGURES + ["psd_pdf", "psd_hist", "phi_m_predicted"]:
        fig.savefig(fig_dir / f"{name}.pdf")
        fig.savefig(fig_dir / f"{name}.png")
    plt.close(fig)
    run_snakemake(tmp, CONFIG, ["paper", "table1", "table2"],
                  extra_args=["--allowed-rules", *RULES, "--nocolor"])
    return tmp


def test_pdf_has_every_caption(workdir):
    pdf = workdir / "results" / "paper" / "paper.pdf"
    assert pdf.read_bytes().startswith(b"%PDF-")
    assert len(typeset.caption_starts(SOURCE.read_text())) == 16  # 11 figures, 5 tables
    assert typeset.missing_captions(SOURCE, pdf) == []
    text = typeset.pdf_text(pdf)
    assert "Reproduction scorecard" in text and "from a size distribution" in text


def test_pdf_shows_no_raw_markup(workdir):
    text = typeset.pdf_text(workdir / "results" / "paper" / "paper.pdf")
    for raw in ("#", "$", "\\", "table(", "newcommand", "sys.inputs", "//", "@fig", "<fig"):
        assert raw not in text, raw
    assert "our Figures 1–10 are its Figures" in text
    assert "Tables 1 and 2 its Tables 1 and 2" in text


def test_numbers_come_from_the_campaign(workdir):
    generated = workdir / "results" / "paper" / "generated"
    params = (generated / "parameters.typ").read_text()
    assert '#let tier = "smoke"' in params
    ns = [str(n) for n in sorted({j.n_particles for j in smoke_jobs()})]
    expected = ns[0] if len(ns) == 1 else ", ".join(ns[:-1]) + " and " + ns[-1]
    assert f'#let n-particles = "{expected}"' in params
    assert '#let mu = "0.2"' in params
    text = typeset.pdf_text(workdir / "results" / "paper" / "paper.pdf")
    assert "Campaign tier: smoke" in text and f"runs have {expected} particles" in text
    score = (generated / "scorecard.typ").read_text()
    n = int(re.search(r'#let claims-total = "(\d+)"', score).group(1))
    rows = (workdir / "results" / "tables" / "claims.csv").read_text().strip().splitlines()
    assert n == len(rows) - 1
    assert f"Of the {n} quantitative statements" in text
    # the predictions arrive as the table of rule phi_m_predicted
    n_pred = len((workdir / "results/fits/phi_m_predicted.csv").read_text().splitlines()) - 1
    assert n_pred >= 1
    assert f"Of the {n_pred} polydisperse suspensions of this tier, {n_pred} have both" in text


def test_latex_tables_are_still_written(workdir):
    tables = workdir / "results" / "tables"
    for name in ("table1", "table2", "phi_m", "claims"):
        assert "\\begin{tabular}" in (tables / f"{name}.tex").read_text(), name
        assert "table(" in (tables / f"{name}.typ").read_text(), name


def test_pdf_bytes_do_not_depend_on_when_it_is_built(workdir, monkeypatch):
    monkeypatch.chdir(workdir)
    pdf = (workdir / "results" / "paper" / "paper.pdf").read_bytes()
    assert typeset.compile_pdf(str(SOURCE), ".", INPUTS) == pdf
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    assert typeset.compile_pdf(str(SOURCE), ".", INPUTS) == pdf


@pytest.fixture(scope="module")
def smoke_run(tmp_path_factory):
    """The whole smoke tier, simulations included, up to the paper (a few CPU minutes)."""
    tmp = tmp_path_factory.mktemp("smoke_paper")
    run_snakemake(tmp, {"tier": "smoke"}, ["paper", "figures"])
    return tmp


@pytest.mark.slow
def test_smoke_tier_paper_pdf(smoke_run):
    """End to end on the smoke tier: every caption in the PDF, every figure file, and the
    scorecard counts equal to the claims table's verdicts."""
    pdf = smoke_run / "results" / "paper" / "paper.pdf"
    assert typeset.missing_captions(SOURCE, pdf) == []
    for name in FIGURES + ["psd_pdf", "psd_hist"]:
        assert (smoke_run / "results" / "figures" / f"{name}.png").stat().st_size > 20_000
    rows = (smoke_run / "results" / "tables" / "claims.csv").read_text().strip().splitlines()
    score = (smoke_run / "results" / "paper" / "generated" / "scorecard.typ").read_text()
    assert f'#let claims-total = "{len(rows) - 1}"' in score


@pytest.mark.slow
def test_smoke_tier_report(smoke_run):
    run_snakemake(smoke_run, {"tier": "smoke"}, ["paper", "figures"],
                  extra_args=["--report", "results/report.html"])
    html = (smoke_run / "results" / "report.html").read_text(errors="replace")
    assert all(f"Figure {n}." in html for n in ("1", "2", "3", "4", "5", "7", "9", "10"))
