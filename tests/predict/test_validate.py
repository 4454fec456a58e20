"""Validation table and its claims rows (pure functions)."""

import math

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from polysusp.analysis.claims import Inputs
from polysusp.analysis.phi_m_map import build_map
from polysusp.errors import UserError
from polysusp.predict.validate import (
    COLUMNS,
    PHI_M_USEFUL,
    case_claims,
    predict_cases,
    predicted_claims,
    prediction_key_case,
    read_table,
    write_table,
)
from polysusp.psd import bidisperse_radii


def _fits(cases, pm, pe):
    return xr.Dataset({"phi_m": ("case", np.array(pm, float)),
                       "phi_m_err": ("case", np.array(pe, float))}, coords={"case": cases})


def test_predict_cases_recovers_a_node_and_flags_missing():
    bi = {f"bi_d{d:g}_z{z:.2f}": 0.62 + 0.03 * (d - 1) * z * (1 - z) * 4
          for d in (1.5, 2) for z in (0.35, 0.65)}
    cases = ["mono", *bi, "normal_a0.20", "lognormal_a0.30"]
    pm = [0.62, *bi.values(), 0.64, math.nan]
    fits = _fits(cases, pm, [0.003] * len(cases))
    map_ds = build_map(fits)
    radii = {"normal_a0.20": bidisperse_radii(2.0, 0.65, 20000)[0],
             "lognormal_a0.30": bidisperse_radii(1.5, 0.35, 20000)[0],
             "normal_a0.10_N9": bidisperse_radii(5.0, 0.5, 2000)[0]}
    df = predict_cases(fits, map_ds, radii)
    assert list(df.columns[:6]) == list(COLUMNS)
    r = df.set_index("case")
    assert r.loc["normal_a0.20", "predicted"] == pytest.approx(bi["bi_d2_z0.65"], abs=5e-4)
    z = (r.loc["normal_a0.20", "predicted"] - 0.64) / math.hypot(
        r.loc["normal_a0.20", "predicted_err"], 0.003)
    assert r.loc["normal_a0.20", "z"] == pytest.approx(z)
    assert r.loc["normal_a0.20", "status"] == "ok"
    assert "no simulated fit" in r.loc["lognormal_a0.30", "status"]
    assert np.isnan(r.loc["lognormal_a0.30", "z"])
    assert "outside the map" in r.loc["normal_a0.10_N9", "status"]
    assert np.isfinite(r.loc["normal_a0.10_N9", "phi_m_desmond_weeks"])


def test_predicted_claims_reach_each_verdict():
    # a: within 0.001 +- 0.0027 (reproduced); b: 0.05 off (contradicted); c: no prediction
    # (not run); d: right on average but +-0.01 errors (inconclusive: cannot exclude the null)
    df = pd.DataFrame({"case": ["a", "b", "c", "d"], "predicted": [0.640, 0.65, math.nan, 0.64],
                       "predicted_err": [0.002, 0.005, math.nan, 0.01],
                       "simulated": [0.641, 0.70, 0.6, 0.64],
                       "simulated_err": [0.002, 0.002, 0.002, 0.002],
                       "z": [-0.35, -9.3, math.nan, 0.0]})
    rows = [c.row(Inputs(None, None)) for c in predicted_claims(df)]
    assert [r["verdict"] for r in rows] == ["reproduced", "contradicted", "not run", "inconclusive"]
    assert rows[0]["our_value"] == pytest.approx(-0.001)
    assert rows[0]["error"] == pytest.approx(math.hypot(0.002, 0.002))
    assert rows[0]["needed_error"] == pytest.approx(PHI_M_USEFUL / 2)
    assert all(r["claim"].startswith("phi_m of ") for r in rows)


def test_prediction_table_round_trip(tmp_path):
    df = pd.DataFrame({"case": ["a"], "predicted": [0.64], "predicted_err": [0.002],
                       "simulated": [math.nan], "simulated_err": [math.nan], "z": [math.nan]})
    write_table(df, tmp_path / "p.csv")
    back = read_table(tmp_path / "p.csv")
    assert back["case"].tolist() == ["a"] and math.isnan(back["simulated"][0])
    (tmp_path / "bad.csv").write_text("case,x\na,1\n")
    with pytest.raises(UserError, match="has no column"):
        read_table(tmp_path / "bad.csv")


def test_prediction_key_names_its_case_and_case_claims_build_their_own_map():
    assert prediction_key_case("predicted_phi_m_normal_a0.20") == "normal_a0.20"
    assert prediction_key_case("predicted_phi_m_") is None
    assert prediction_key_case("phi_m_mono") is None
    cases = ["mono", "bi_d2_z0.35", "bi_d2_z0.65", "normal_a0.20"]
    fits = _fits(cases, [0.62, 0.64, 0.65, 0.648], [0.002] * 4)
    radii = {"normal_a0.20": bidisperse_radii(2.0, 0.65, 20000)[0]}
    (claim,) = case_claims(fits, None, radii)
    row = claim.row(Inputs(None, None))
    assert row["key"] == "predicted_phi_m_normal_a0.20"
    assert row["our_value"] == pytest.approx(0.65 - 0.648, abs=5e-4)  # the node it sits on
