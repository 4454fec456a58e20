"""Table writers: CSV round trip and LaTeX structure."""

import csv

import pytest

from polysusp.psd.tables import (
    TABLE2_COLUMNS,
    table1_tex,
    table2_rows,
    table2_tex,
    write_table2_csv,
)

ALPHAS = [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]


def test_csv_round_trip(tmp_path):
    rows = table2_rows(ALPHAS, {("lognormal", 0.3): {"alpha": 0.27, "skewness": 0.63, "n_particles": 1000}})
    path = tmp_path / "t.csv"
    write_table2_csv(rows, path)
    with open(path) as fh:
        back = list(csv.DictReader(fh))
    assert list(back[0]) == list(TABLE2_COLUMNS) and len(back) == 12
    for r, b in zip(rows, back, strict=True):
        assert float(b["delta"]) == pytest.approx(r["delta"], abs=1e-6)
    assert back[-1]["sampled"] == "1" and float(back[-1]["alpha_sampled"]) == pytest.approx(0.27)


def test_table2_tex_layout():
    rows = table2_rows(ALPHAS, {("normal", 0.2): {"alpha": 0.199, "skewness": 0.05, "n_particles": 1000}})
    tex = table2_tex(rows)
    body = [ln for ln in tex.splitlines() if ln.startswith("$0.")]
    assert len(body) == 6 and all(ln.count("&") == 7 for ln in body)
    assert body[3].startswith("$0.20$ (0.20) & $0.00$ (0.05) & $1.50$")   # sampled in parentheses
    assert body[5].startswith(r"$0.30$\,$^{a}$ & $0.00$ & $1.86$")         # not sampled: footnote a
    assert "$-0.00$" not in tex


def test_table1_tex():
    tex = table1_tex([0.2])
    assert tex.count(r"\begin{tabular}") == 2
    # normal: mu = 1, sigma = alpha; log-normal: sigma^2 = ln(1.04), mu = -sigma^2/2
    assert "$0.20$ & $1.0000$ & $0.2000$ & $0.0000$ & $-0.0196$ & $0.1980$ & $0.6080$" in tex
