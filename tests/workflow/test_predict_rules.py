"""Rules phi_m_map and phi_m_predicted on a synthetic campaign (known phi_m per case).

Sampled radius files and synthetic run files are written where rules psd_sample and
simulate would put them, so that Snakemake runs only the aggregation, fit and prediction
rules (checked)."""

import csv

import numpy as np
import pytest
import xarray as xr

from polysusp.analysis.synthetic import write_synthetic_campaign
from polysusp.psd import sample_psd
from polysusp.psd.io import write_dataset

from .conftest import TINY_PSD, run_snakemake

pytestmark = pytest.mark.workflow

PHIS = [0.50, 0.55, 0.60]
CONFIG = {
    "psd": {**TINY_PSD, "cases": {"normal": [0.20], "lognormal": [0.30]}},
    "simulation": {"n_particles": 200, "strain": 4.0, "transient": 1.0, "seeds": [1]},
    "campaign": {
        "groups": [
            {"name": "map", "mono": True, "bidisperse": {"delta": [1.5, 2], "zeta": [0.35, 0.65, 0.85]},
             "phi": PHIS},
            {"name": "poly", "normal": {"alpha": [0.20]}, "lognormal": {"alpha": [0.30]},
             "phi": PHIS},
        ],
        "claims": {"deltas": [2]},
    },
}
TARGETS = ["results/fits/phi_m_map.nc", "results/fits/phi_m_predicted.csv",
           "results/tables/claims.csv"]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("predict")
    for fam, a in (("normal", 0.20), ("lognormal", 0.30)):
        ds = sample_psd(fam, a, n=200, candidates=20, seed=1)
        write_dataset(ds, tmp / "results" / "psd" / f"{fam}_a{a:.2f}.nc")
    write_synthetic_campaign(CONFIG, tmp, max_particles=40, noise=0.02)
    proc = run_snakemake(tmp, CONFIG, TARGETS)
    return tmp, proc.stdout + proc.stderr


def test_only_analysis_and_prediction_rules_ran(workdir):
    out = workdir[1]
    assert "rule simulate" not in out and "rule psd_sample" not in out
    for rule in ("phi_m_map", "phi_m_predicted", "fit_maron_pierce", "claims_table"):
        assert f"rule {rule}:" in out


def test_map_file(workdir):
    with xr.open_dataset(workdir[0] / "results/fits/phi_m_map.nc") as ds:
        assert int(ds.attrs["n_bidisperse_nodes"]) == 6
        assert set(ds["source_case"].values.astype(str)) >= {"mono", "bi_d1.5_z0.35"}
        assert np.isfinite(ds.attrs["amp_N2"]) and np.isfinite(ds.attrs["amp_Pi"])


def test_predicted_csv(workdir):
    with open(workdir[0] / "results/fits/phi_m_predicted.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["case"] for r in rows] == ["lognormal_a0.30", "normal_a0.20"]
    assert list(rows[0])[:6] == ["case", "predicted", "predicted_err", "simulated",
                                 "simulated_err", "z"]
    for r in rows:
        assert r["status"] == "ok"
        p, pe, s, se, z = (float(r[k]) for k in ("predicted", "predicted_err", "simulated",
                                                 "simulated_err", "z"))
        assert 0.55 < p < 0.75 and pe > 0 and se > 0
        assert z == pytest.approx((p - s) / np.hypot(pe, se), rel=1e-4)
    assert (workdir[0] / "results/figures/phi_m_predicted.png").stat().st_size > 1000


def test_claims_table_has_one_prediction_row_per_case(workdir):
    """Each polydisperse case is a claims row whose value is predicted - fitted phi_m."""
    from polysusp.predict.validate import PREDICTION_CLAIM, prediction_case

    with open(workdir[0] / "results/fits/phi_m_predicted.csv") as fh:
        predicted = {r["case"]: r for r in csv.DictReader(fh)}
    with open(workdir[0] / "results/tables/claims.csv") as fh:
        rows = {prediction_case(r["claim"]): r for r in csv.DictReader(fh)
                if prediction_case(r["claim"])}
    assert set(rows) == set(predicted) == {"normal_a0.20", "lognormal_a0.30"}
    for case, r in rows.items():
        p = predicted[case]
        assert r["claim"] == PREDICTION_CLAIM.format(case=case)
        assert float(r["our_value"]) == pytest.approx(
            float(p["predicted"]) - float(p["simulated"]), abs=1e-4)
        assert float(r["error"]) == pytest.approx(
            np.hypot(float(p["predicted_err"]), float(p["simulated_err"])), rel=0.01)
        assert r["verdict"] in ("reproduced", "contradicted", "inconclusive")
