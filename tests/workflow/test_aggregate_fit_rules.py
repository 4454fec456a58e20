"""Rules aggregate_*, fit_maron_pierce and claims_table on synthetic run files.

The run files of a small campaign are written with polysusp.analysis.synthetic (known
Maron-Pierce phi_m per case) where rule `simulate` would put them, after the package sources
and the sampled radius files (the claims table also takes the phi_m predicted from them), so
Snakemake takes them as up to date and runs only the aggregation and fit rules (checked).
"""

import csv

import numpy as np
import pytest
import xarray as xr

from polysusp.analysis.campaign import expand_campaign, radius_source
from polysusp.analysis.synthetic import synthetic_phi_m, write_synthetic_campaign
from polysusp.psd import sample_psd
from polysusp.psd.io import write_dataset

from .conftest import TINY_PSD, run_snakemake

pytestmark = pytest.mark.workflow

CONFIG = {
    "psd": TINY_PSD,
    "simulation": {"n_particles": 24, "strain": 4.0, "transient": 1.0, "seeds": [1, 2]},
    "campaign": {
        "groups": [
            {"name": "zeta", "mono": True, "bidisperse": {"delta": [2], "zeta": [0.35, 0.65]},
             "phi": [0.60]},
            {"name": "collapse", "mono": True, "bidisperse": {"delta": [2], "zeta": [0.65]},
             "phi": [0.45, 0.50, 0.55, 0.60],
             "claims": ["phi_m_mono", "predicted_phi_m_normal_a0.20"]},
            {"name": "poly", "normal": {"alpha": [0.20]}, "equivalent": True,
             "phi": [0.45, 0.50, 0.55, 0.60], "claims": ["predicted_phi_m_normal_a0.20"]},
        ],
        "claims": {"deltas": [2]},
    },
}
TARGETS = ["results/datasets/rheology.nc", "results/datasets/particle_stress.nc",
           "results/datasets/pair_distribution.nc", "results/fits/maron_pierce.csv",
           "results/tables/claims.csv", "results/tables/claims.tex"]
RULES = ["aggregate_rheology", "aggregate_particle_stress", "aggregate_pair_distribution",
         "fit_maron_pierce", "phi_m_map", "phi_m_predicted", "claims_table"]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("aggregate")
    jobs = expand_campaign(CONFIG)
    for j in jobs:
        if j.case == "normal_a0.20":
            path = radius_source(j.case, j.n_particles, TINY_PSD["n_particles"])["file"]
            write_dataset(sample_psd("normal", 0.20, n=j.n_particles, candidates=20, seed=1),
                          tmp / path)
    assert len(write_synthetic_campaign(CONFIG, tmp, noise=0.05)) == len(jobs)
    proc = run_snakemake(tmp, CONFIG, TARGETS)
    return tmp, jobs, proc.stdout + proc.stderr


def test_only_the_analysis_rules_ran(workdir):
    out = workdir[2]
    assert "rule simulate" not in out and "rule psd_sample" not in out
    for rule in RULES:
        assert f"rule {rule}:" in out


def test_rheology_dataset(workdir):
    tmp, jobs, _ = workdir
    with xr.open_dataset(tmp / "results/datasets/rheology.nc") as ds:
        assert ds.attrs["tier"] == "smoke"
        assert set(ds["case"].values) == {j.case for j in jobs}
        assert list(ds["phi"].values) == [0.45, 0.50, 0.55, 0.60]
        assert int(ds["mask"].sum()) == len({(j.case, j.phi) for j in jobs})
        assert not bool(ds["mask"].sel(case="bi_d2_z0.35", phi=0.45))
        assert np.isnan(float(ds["eta_r"].sel(case="bi_d2_z0.35", phi=0.45)))
        assert ds.sizes["seed"] == 2


def test_fits_and_claims(workdir):
    tmp, _, _ = workdir
    with xr.open_dataset(tmp / "results/fits/maron_pierce.nc") as fits:
        for case in ("mono", "bi_d2_z0.65"):
            f = fits.sel(case=case)
            assert abs(float(f["phi_m"]) - synthetic_phi_m(case)) < 4 * float(f["phi_m_err"]) + 1e-4
    with open(tmp / "results/fits/maron_pierce.csv") as fh:
        rows = {r["case"]: r for r in csv.DictReader(fh)}
    assert float(rows["mono"]["phi_m"]) == pytest.approx(0.62, abs=0.005)
    with open(tmp / "results/tables/claims.csv") as fh:
        claims = list(csv.DictReader(fh))
    assert {"claim", "paper_value", "null", "our_value", "error", "verdict",
            "needed_error"} <= set(claims[0])
    assert any(r["claim"].startswith("zeta at the eta_r minimum, delta=2") for r in claims)
    assert (tmp / "results/tables/claims.tex").read_text().startswith(r"\begin{tabular}")
    assert (tmp / "results/logs/fit/claims.log").exists()


def test_particle_stress_and_pair_distribution(workdir):
    tmp, _, _ = workdir
    with xr.open_dataset(tmp / "results/datasets/particle_stress.nc") as ps:
        assert set(ps["case"].values) == {"normal_a0.20", "eqbi_normal_a0.20"}
        assert ps.attrs["phi"] == 0.6 and ps.sizes["particle"] == 48
    with xr.open_dataset(tmp / "results/datasets/pair_distribution.nc") as pd:
        assert set(pd["case"].values) == {"bi_d2_z0.35", "bi_d2_z0.65"}
        assert pd["g"].dims == ("case", "pair", "x", "y")


def test_per_claim_target_uses_its_groups_runs(workdir):
    """claim_<key> aggregates and fits exactly the runs of the groups naming the claim and
    writes its row; on these runs (mono at every phi) it equals the full table's row."""
    tmp, _, _ = workdir
    proc = run_snakemake(tmp, CONFIG, ["claim_phi_m_mono"])
    out = proc.stdout + proc.stderr
    assert "rule claim_row:" in out and "rule simulate" not in out
    with open(tmp / "results/claims/phi_m_mono.csv") as fh:
        (row,) = list(csv.DictReader(fh))
    with open(tmp / "results/tables/claims.csv") as fh:
        full = {r["key"]: r for r in csv.DictReader(fh)}
    assert row["key"] == "phi_m_mono"
    assert row["our_value"] == full["phi_m_mono"]["our_value"]
    assert row["verdict"] == full["phi_m_mono"]["verdict"]
    key = "predicted_phi_m_normal_a0.20"  # the map of the claim's own runs, the case's radii
    run_snakemake(tmp, CONFIG, [f"claim_{key}"])
    with open(tmp / f"results/claims/{key}.csv") as fh:
        (row,) = list(csv.DictReader(fh))
    assert row["verdict"] != "not run" and float(row["error"]) > 0
    for col in ("our_value", "error", "verdict"):
        assert row[col] == full[key][col]
    bad = run_snakemake(tmp, CONFIG, ["results/claims/collapse.csv"], check=False)
    assert bad.returncode != 0 and "no campaign group names the claim 'collapse'" in (
        bad.stdout + bad.stderr)
