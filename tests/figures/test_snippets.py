"""polysusp.figures.snippets: the generated Typst of the text's numbers and of the phi_m and
claims tables; each snippet is compiled with Typst and its rendered text checked."""

import io

import numpy as np
import pandas as pd
import pytest
import typst
from pypdf import PdfReader

from polysusp.analysis import synthetic
from polysusp.errors import UserError
from polysusp.figures import snippets


def render(markup: str, files: dict[str, str] | None = None, tmp_path=None) -> str:
    """Text of the PDF made of ``markup``; ``files`` are written under ``tmp_path`` first."""
    for name, text in (files or {}).items():
        (tmp_path / name).write_text(text)
    pdf = typst.compile(("#set page(width: 30cm, height: auto)\n" + markup).encode(),
                        root=str(tmp_path) if tmp_path else None, ignore_system_fonts=True)
    text = "\n".join(p.extract_text() for p in PdfReader(io.BytesIO(pdf)).pages)
    return " ".join(text.split())


#: the statement of a prediction's row in the claims table, as the workflow passes it in
STATEMENT = "phi_m of {case} predicted from its size distribution"
NO_PREDICTIONS = pd.DataFrame({"case": []})
CLAIMS = pd.DataFrame({"claim": ["a_1 & b", "b", "c", "d"], "paper_value": ["> 0.9", "x", "y", "z"],
                       "our_value": ["0.9602", "nan", "1.5", "-1.039"], "error": ["0.0013", "nan", "", "0.1"],
                       "verdict": ["reproduced", "not run", "inconclusive", "reproduced"]})


def test_scorecard_counts_verdicts_and_renders(tmp_path):
    assert snippets.verdict_counts(CLAIMS) == {"reproduced": 2, "contradicted": 0,
                                               "inconclusive": 1, "not run": 1}
    typ = snippets.scorecard_typ(CLAIMS, NO_PREDICTIONS, STATEMENT)
    assert '#let claims-total = "4"' in typ and '#let claims-reproduced = "2"' in typ
    assert '#let claims-not-run = "1"' in typ
    text = render('#import "/s.typ" as s\n#s.claims-total: #s.verdict-summary. #s.scorecard-table',
                  {"s.typ": typ}, tmp_path)
    assert text.startswith("4: 2 reproduced, 0 contradicted, 1 inconclusive")
    assert "a_1 & b reproduced b not run c inconclusive d reproduced" in text


def test_scorecard_refuses_an_old_claims_table():
    with pytest.raises(UserError, match="rebuild it"):
        snippets.verdict_counts(pd.DataFrame({"claim": ["a"], "verdict": ["yes"]}))


def test_claims_table_shows_the_csv_cells(tmp_path):
    text = render(snippets.claims_table_typ(CLAIMS), tmp_path=tmp_path)
    assert text.startswith("Claim Paper Ours Error Verdict a_1 & b > 0.9 0.9602 0.0013 reproduced")
    assert "b x – – not run" in text and "c y 1.5 – inconclusive" in text
    assert "d z \u22121.039 0.1 reproduced" in text


def test_numbers_have_no_exponent_when_large():
    assert snippets._num(208.7, 2) == "210" and snippets._num(0.001, 4) == "0.001"
    assert snippets._num(float("nan")) == "--"


def test_phi_m_tables_have_the_same_rows(fits, tmp_path):
    rows = snippets.phi_m_rows(fits)
    assert len(rows) == fits.sizes["case"] and rows[0]["case"] == "mono"
    tex = snippets.phi_m_table_tex(fits)
    assert tex.count(r"\\") == len(rows) + 1
    pm = float(fits["phi_m"].sel(case="mono"))
    assert f"monodisperse & ${pm:.3f} \\pm 0.003$" in tex
    text = render(snippets.phi_m_table_typ(fits), tmp_path=tmp_path)
    assert text.startswith("Suspension") and f"monodisperse {pm:.3f} ± 0.003" in text
    assert text.count("±") == tex.count(r"\pm")


def test_case_labels_in_both_languages():
    assert snippets._case_tex("bi_d2_z0.50") == r"bidisperse $\delta=2$, $\zeta=0.50$"
    assert snippets._case_typ("bi_d2_z0.50") == "[bidisperse $delta=2$, $zeta=0.50$]"
    assert snippets._case_tex("normal_a0.20_N2000") == r"normal $\alpha=0.20$, $N=2000$"
    assert snippets._case_typ("mono") == "[monodisperse]"


def test_parameters_from_jobs(tmp_path):
    from types import SimpleNamespace as J

    jobs = [J(case="mono", phi=0.6, seed=1, n_particles=200, strain=1.5, transient=0.5),
            J(case="normal_a0.20", phi=0.55, seed=2, n_particles=200, strain=1.5,
              transient=0.5)]
    s = snippets.run_summary(jobs, {"tier": "default"})
    s["illustration"] = r"normal, $\alpha = 0.20$"
    rheo = synthetic.rheology()
    rheo.attrs["param_mu"] = 0.3  # the parameters are those the run files record
    typ = snippets.parameters_typ({**s, "model": snippets.model_parameters(rheo)})
    assert '#let n-particles = "200"' in typ and '#let seeds = "1 and 2"' in typ
    assert '#let mu = "0.3"' in typ and '#let phi-values = "0.55 and 0.6"' in typ
    assert '#let roughness = "0.001"' in typ and '#let lub-max-gap = "0.5"' in typ
    assert "kn" not in typ
    rheo.attrs = {k: v for k, v in rheo.attrs.items() if not k.startswith("param_")}
    with pytest.raises(UserError, match="records no model parameters"):
        snippets.model_parameters(rheo)
    text = render('#import "/p.typ" as p\n$mu = #p.mu$, #p.illustration-left, #p.tier',
                  {"p.typ": typ}, tmp_path)
    assert text.replace("\U0001d707", "μ").replace("\U0001d6fc", "α") == \
        "μ = 0.3, normal, α = 0.20, default"


def test_highlights_render(rheology, fits, tmp_path):
    typ = snippets.highlights_typ(rheology, fits)
    pm = f"{float(fits['phi_m'].sel(case='mono')):.3f}"
    assert f'#let phi-m-mono = "{pm}"' in typ
    text = render('#import "/h.typ" as h\n#h.phi-m-mono #h.phi-mono-max #h.error-method',
                  {"h.typ": typ}, tmp_path)
    assert text.startswith(f"{pm} 0.6 ")


def test_error_method_is_the_recorded_one():
    from polysusp.stats import ERROR_METHOD

    assert snippets.error_method_text({"error_method": ERROR_METHOD}) == ERROR_METHOD
    assert snippets.error_method_text({}) == "not recorded"


@pytest.mark.parametrize("layered", [None, 2.5, 9.0])
def test_layered_sentence_names_layered_points_or_says_none(layered):
    rheo = synthetic.rheology()
    if layered is None:
        assert "predate" in snippets.layered_sentence(rheo)
        return
    order = np.full((rheo.sizes["case"], rheo.sizes["phi"]), 2.5)
    rheo = rheo.assign(layer_order=(("case", "phi"), order))
    if layered == 2.5:
        assert snippets.layered_sentence(rheo).startswith("No run of this tier is layered")
        rheo.attrs["layered_threshold"] = 2.0  # the threshold is the dataset's
        assert "S_y above 2," in snippets.layered_sentence(rheo)
        return
    rheo["layer_order"].loc[{"case": "mono"}] = np.where(np.isclose(rheo["phi"], 0.6), 9.0, 2.5)
    text = snippets.layered_sentence(rheo)
    assert "mono at phi = 0.6 (S_y = 9)" in text and "bi_d" not in text
    assert "#let layered-sentence = " in snippets.highlights_typ(rheo, synthetic.maron_pierce(rheo))
    assert "left out" not in text
    # a layered run left out of a point with disordered runs: named, the point not layered
    rheo["layer_order"].loc[{"case": "mono"}] = 2.5
    rheo = rheo.assign(n_layered=(("case", "phi"), np.zeros(order.shape, int)))
    rheo["n_layered"].loc[{"case": "mono", "phi": 0.6}] = 1
    text = snippets.layered_sentence(rheo)
    assert text.startswith("No point of this tier is layered")
    assert text.endswith("1 layered run (1 of mono at phi = 0.6) is left out of the mean of a "
                         "point whose other runs stayed disordered.")


def test_scorecard_knows_exactly_the_verdicts_of_the_claims():
    from polysusp.analysis.claims import VERDICTS

    assert list(snippets.VERDICTS) == list(VERDICTS)


def test_prediction_summary_counts_the_prediction_rows_only():
    P = STATEMENT
    rows = pd.DataFrame({
        "claim": [P.format(case="normal_a0.20"), P.format(case="lognormal_a0.30"),
                  P.format(case="normal_a0.10"), "phi_m of mono",
                  "normal_a0.20 eta_r within error of mono"],
        "our_value": ["-0.0123", "0.004", "nan", "0.6", "9"],
        "error": ["0.004", "0.003", "nan", "0.01", "0.1"],
        "verdict": ["contradicted", "inconclusive", "not run", "reproduced", "reproduced"]})
    pred = pd.DataFrame({"case": ["lognormal_a0.30", "normal_a0.10", "normal_a0.20"]})
    text = snippets.prediction_summary(rows, pred, P)
    assert text.startswith("Of the 3 polydisperse suspensions of this tier, 2 have both")
    assert "1 contradicted and 1 inconclusive;" in text
    assert text.endswith("is \u22120.012 \u00b1 0.004 (normal_a0.20).")
    one = snippets.prediction_summary(rows, pred.iloc[:2], P)
    assert "2 polydisperse suspensions of this tier, 1 has both" in one
    assert "is +0.004 \u00b1 0.003 (lognormal_a0.30)." in one
    assert "none is tested" in snippets.prediction_summary(rows, pred.iloc[1:2], P)
    assert "no polydisperse case" in snippets.prediction_summary(rows, NO_PREDICTIONS, P)
    assert '#let prediction-summary = "Of the 3' in snippets.scorecard_typ(rows, pred, P)
    # a case of the prediction table without its claims row: the claims table is stale
    with pytest.raises(UserError, match="no row 'phi_m of normal_a0.30 predicted.*rebuild"):
        snippets.prediction_summary(rows, pd.DataFrame({"case": ["normal_a0.30"]}), P)


def test_prediction_table_is_read_as_data(tmp_path):
    """The table rule phi_m_predicted writes (polysusp.predict.validate.write_table), read by
    the snippets without importing predict; its statement is the one the workflow passes."""
    import math

    from polysusp.predict import validate

    df = pd.DataFrame([{**{k: math.nan for k in validate.COLUMNS + validate.EXTRA},
                        "case": "normal_a0.20", "predicted": 0.66, "predicted_err": 0.002,
                        "simulated": 0.65, "simulated_err": 0.003, "status": "ok"}],
                      columns=list(validate.COLUMNS + validate.EXTRA))
    path = tmp_path / "phi_m_predicted.csv"
    validate.write_table(df, path)
    table = snippets.read_predictions(path)
    assert list(table["case"]) == ["normal_a0.20"]
    assert STATEMENT == validate.PREDICTION_CLAIM
    claims = pd.DataFrame({"claim": [validate.PREDICTION_CLAIM.format(case="normal_a0.20")],
                           "our_value": ["0.01"], "error": ["0.0036"], "verdict": ["inconclusive"]})
    assert snippets.prediction_summary(claims, table, validate.PREDICTION_CLAIM).endswith(
        "is +0.010 \u00b1 0.004 (normal_a0.20).")
    (tmp_path / "bad.csv").write_text("name,value\na,1\n")
    with pytest.raises(UserError, match="bad.csv has no column case"):
        snippets.read_predictions(tmp_path / "bad.csv")
    with pytest.raises(UserError, match="missing.csv cannot be read"):
        snippets.read_predictions(tmp_path / "missing.csv")
