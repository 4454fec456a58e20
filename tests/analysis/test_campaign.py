"""Config -> job grid: names, dedup, overrides, resources, dataset selections, errors."""

import numpy as np
import pytest

from polysusp.analysis import campaign as cp
from polysusp.errors import UserError

CFG = {
    "simulation": {"n_particles": 100, "strain": 3.0, "transient": 0.5, "seeds": [1, 2]},
    "campaign": {"groups": [
        {"name": "eta_vs_zeta", "bidisperse": {"delta": [2, 4], "zeta": [0, 0.5, 0.65, 1]},
         "phi": [0.6]},
        {"name": "collapse", "mono": True, "bidisperse": {"delta": [2], "zeta": [0.65]},
         "phi": [0.5, 0.6]},
        {"name": "poly", "normal": {"alpha": [0.2]}, "lognormal": {"alpha": [0.3]},
         "equivalent": True, "phi": [0.6]},
        {"name": "finite_size", "normal": {"alpha": [0.2]}, "phi": [0.6], "n_particles": 200,
         "seeds": [1]},
    ]},
}


def test_case_names_follow_design():
    Case = cp.Case
    assert Case("bidisperse", delta=2, zeta=0.65).name == "bi_d2_z0.65"
    assert Case("bidisperse", delta=3, zeta=0.15).name == "bi_d3_z0.15"
    assert Case("bidisperse", delta=2, zeta=1.0).name == "mono"
    assert Case("normal", alpha=0.2).name == "normal_a0.20"
    assert Case("eqbi_lognormal", alpha=0.3).name == "eqbi_lognormal_a0.30"
    assert Case("normal", alpha=0.2).with_n(2000, 1000).name == "normal_a0.20_N2000"
    for name in ("mono", "bi_d2.5_z0.50", "lognormal_a0.05_N2000", "eqbi_normal_a0.10"):
        info = Case.parse(name)
        assert Case(info.family, delta=info.delta, zeta=info.zeta, alpha=info.alpha,
                    n=info.n).name == name
    with pytest.raises(UserError):
        Case.parse("bidisperse_2")


def test_expand_dedups_mono_and_counts_jobs():
    jobs = cp.expand_campaign(CFG)
    keys = [(j.case, j.phi_str, j.seed) for j in jobs]
    assert len(keys) == len(set(keys))
    cases = cp.cases_of(jobs)
    assert "mono" in cases and "bi_d2_z0.00" not in cases
    # eta_vs_zeta: 2 delta x 2 zeta (+ mono) at 1 phi; collapse: mono + 1 case at 2 phi
    # (mono and bi_d2_z0.65 at 0.6 shared); poly: 4 cases; finite size: 1 case, 1 seed
    n_cases_phi = 4 + 1 + 1 + 1 + 4
    assert len(jobs) == 2 * n_cases_phi + 1
    fs = [j for j in jobs if j.case == "normal_a0.20_N200"]
    assert len(fs) == 1 and fs[0].n_particles == 200
    assert all(j.path.startswith("results/runs/case~") for j in jobs)
    assert cp.job_index(jobs)[("mono", "0.60", 2)].strain == 3.0
    assert cp.psd_cases(jobs) == {"normal_a0.20": 100, "lognormal_a0.30": 100,
                                  "eqbi_normal_a0.20": 100, "eqbi_lognormal_a0.30": 100,
                                  "normal_a0.20_N200": 200}


def test_conflicting_groups_and_bad_phi_are_user_errors():
    bad = {"simulation": CFG["simulation"], "campaign": {"groups": [
        {"name": "a", "mono": True, "phi": [0.6]},
        {"name": "b", "mono": True, "phi": [0.6], "strain": 9.0}]}}
    with pytest.raises(UserError, match="different strain"):
        cp.expand_campaign(bad)
    with pytest.raises(UserError, match="two decimals"):
        cp.expand_campaign({"campaign": {"groups": [{"mono": True, "phi": [0.605]}]}})
    with pytest.raises(UserError, match="no campaign.groups"):
        cp.expand_campaign({})


def test_resources_scale_with_size_and_strain():
    cost = cp.simulation_settings({})["cost"]
    small = cp.estimate_resources(100, 1.0, cost)
    big = cp.estimate_resources(2000, 30.0, cost)
    assert small["runtime"] >= 2 and big["runtime"] > 10 * small["runtime"]
    assert big["mem_mb"] > small["mem_mb"]


def test_dataset_selections():
    jobs = cp.expand_campaign(CFG)
    ps = cp.dataset_runs(jobs, "particle_stress", CFG)
    assert {j.case for j in ps} == {"normal_a0.20", "lognormal_a0.30", "eqbi_normal_a0.20",
                                    "eqbi_lognormal_a0.30", "normal_a0.20_N200"}
    pd = cp.dataset_runs(jobs, "pair_distribution", CFG)
    assert {j.case for j in pd} == {"bi_d2_z0.50", "bi_d2_z0.65"}
    assert len(cp.dataset_runs(jobs, "rheology", CFG)) == len(jobs)


def test_radius_sources_and_model_args():
    assert cp.radius_source("mono", 40) == {"args": "--mono --n 40"}
    assert cp.radius_source("bi_d2_z0.65", 40)["args"] == "--bidisperse 2 0.65 --n 40"
    # psd files carry _N<n> when N differs from psd.n_particles
    assert cp.radius_source("normal_a0.20", 1000, 1000) == {"file": "results/psd/normal_a0.20.nc"}
    assert cp.radius_source("eqbi_lognormal_a0.30", 40, 1000) == {
        "file": "results/psd/eqbi_lognormal_a0.30_N40.nc"}
    assert cp.radius_source("normal_a0.20_N2000", 2000, 1000) == {
        "file": "results/psd/normal_a0.20_N2000.nc"}
    args = cp.model_args({"mu": 0.2, "kn": None, "solver": "pcg"})
    assert args == "--mu 0.2 --solver pcg"


def test_campaign_rules_functions():
    from types import SimpleNamespace as W

    rules = cp.CampaignRules({**CFG, "psd": {"n_particles": 100}})
    wc = W(case="normal_a0.20", phi="0.60", seed="2")
    assert rules.radius_input(wc) == {"radii": "results/psd/normal_a0.20.nc"}
    p = rules.params(wc)
    assert p["strain"] == 3.0 and p["radius_args"] == "--radii results/psd/normal_a0.20.nc"
    assert rules.radius_input(W(case="mono", phi="0.50", seed="1")) == {}
    r1 = rules.resources(wc, 1)
    assert rules.resources(wc, 2)["mem_mb"] == 2 * r1["mem_mb"]
    with pytest.raises(ValueError, match="not in the campaign"):
        rules.job(W(case="mono", phi="0.45", seed="1"))
    assert len(rules.dataset_files("rheology")()) == len(rules.run_files)
    only_mono = cp.CampaignRules({"campaign": {"groups": [{"mono": True, "phi": [0.5]}]}})
    with pytest.raises(UserError, match="no runs for pair_distribution"):
        only_mono.dataset_files("pair_distribution")(None)


def test_small_boxes_get_more_particles():
    """delta = 4, zeta = 0.15 has one large sphere of radius ~4: at N = 100 the box would be
    shorter than 4 largest radii, which the engine refuses; the job gets the smallest N that
    fits, at every phi of the case, without a name suffix."""
    from polysusp.psd import bidisperse_radii

    cfg = {"simulation": {"n_particles": 100}, "campaign": {"groups": [
        {"name": "a", "mono": True, "bidisperse": {"delta": [4], "zeta": [0.15]},
         "phi": [0.5, 0.6]}]}}
    jobs = {(j.case, j.phi_str): j for j in cp.expand_campaign(cfg)}
    n = jobs[("bi_d4_z0.15", "0.60")].n_particles
    assert n == jobs[("bi_d4_z0.15", "0.50")].n_particles > 100
    assert jobs[("mono", "0.60")].n_particles == 100
    for m, fits in ((n, True), (n - 10, False)):
        a, _ = bidisperse_radii(4, 0.15, m)
        side = (np.sum(4 / 3 * np.pi * a**3) / 0.6) ** (1 / 3)
        assert (side >= cp.BOX_RADII * a.max()) == fits


def test_box_rule_matches_the_engine():
    """Just below the minimum N the engine's packer refuses the box (the rule is the same)."""
    from polysusp.psd import bidisperse_radii
    from polysusp.sim.initial import random_configuration

    n = cp.min_particles_bidisperse(3, 0.35, 0.6, step=1)
    a, _ = bidisperse_radii(3, 0.35, n - 1)
    with pytest.raises(UserError, match="periodic images"):
        random_configuration(a, 0.6, seed=0)


def test_precision_targeted_groups():
    """target_error/max_strain per tier or per group reach polysusp simulate; resources are
    sized for the cap; a fixed-length job gets only the block settings of its error estimate."""
    from types import SimpleNamespace as W

    cfg = {"simulation": {**CFG["simulation"], "target_error": 0.05, "max_strain": 12.0},
           "campaign": {"groups": [
               {"name": "dense", "mono": True, "phi": [0.6]},
               {"name": "dilute", "mono": True, "phi": [0.5], "target_error": None}]}}
    rules = cp.CampaignRules(cfg)
    dense, dilute = W(case="mono", phi="0.60", seed="1"), W(case="mono", phi="0.50", seed="1")
    assert rules.params(dense)["stop_args"] == "--target-error 0.05 --max-strain 12.0"
    assert rules.params(dilute)["stop_args"] == ""
    assert rules.job(dilute).max_strain is None and rules.job(dilute).strain_cap == 3.0
    cost = rules.sim["cost"]
    assert rules.resources(dense) == cp.estimate_resources(100, 12.0, cost)
    assert rules.resources(dilute) == cp.estimate_resources(100, 3.0, cost)
    for sim, msg in (({"target_error": 0.05}, "needs max_strain"),
                     ({"target_error": 0.05, "max_strain": 2.0}, "needs max_strain >= strain"),
                     ({"target_error": 2.0, "max_strain": 9.0}, r"in \(0, 1\)")):
        with pytest.raises(UserError, match=msg):
            cp.expand_campaign({"simulation": {**CFG["simulation"], **sim},
                                "campaign": {"groups": [{"mono": True, "phi": [0.6]}]}})
    clash = {"simulation": CFG["simulation"], "campaign": {"groups": [
        {"name": "a", "mono": True, "phi": [0.6]},
        {"name": "b", "mono": True, "phi": [0.6], "target_error": 0.1, "max_strain": 9.0}]}}
    with pytest.raises(UserError, match="target_error"):
        cp.expand_campaign(clash)


def test_claim_runs_are_the_runs_of_the_groups_naming_the_claim():
    cfg = {"simulation": {"n_particles": 100, "strain": 4.0, "transient": 1.0, "seeds": [1]},
           "campaign": {"groups": [
               {"name": "a", "mono": True, "phi": [0.5, 0.6], "claims": ["phi_m_mono"]},
               {"name": "b", "mono": True, "phi": [0.6], "seeds": [1, 2, 3],
                "claims": ["phi_m_mono", "reduction_normal_a0.20"]},
               {"name": "c", "normal": {"alpha": [0.2]}, "phi": [0.6]}]}}
    assert cp.claim_keys(cfg) == ["phi_m_mono", "reduction_normal_a0.20"]
    runs = cp.claim_runs(cfg, "phi_m_mono")
    assert [(j.case, j.phi_str, j.seed) for j in runs] == [
        ("mono", "0.50", 1), ("mono", "0.60", 1), ("mono", "0.60", 2), ("mono", "0.60", 3)]
    assert {j.case for j in cp.claim_runs(cfg, "reduction_normal_a0.20")} == {"mono"}
    # a point's seeds from a group that names another claim are in the point's mean too
    cfg["campaign"]["groups"][2]["claims"] = ["reduction_normal_a0.20"]
    cfg["campaign"]["groups"].append({"name": "d", "normal": {"alpha": [0.2]}, "phi": [0.6],
                                      "seeds": [4, 5]})
    assert [(j.case, j.seed) for j in cp.claim_runs(cfg, "reduction_normal_a0.20")
            if j.case != "mono"] == [("normal_a0.20", 1), ("normal_a0.20", 4), ("normal_a0.20", 5)]
    with pytest.raises(UserError, match="no campaign group names the claim 'collapse'"):
        cp.claim_runs(cfg, "collapse")


def test_every_claim_the_decide_tier_names_is_one_its_runs_form(tmp_path):
    """A typo in a group's claims would only show after hours of runs (claim_row: 'cannot
    be formed'): every key config/decide.yaml names is a row of the claims table of its own
    runs (synthetic run files of the tier's campaign), or the prediction of one of its
    polydisperse cases; and its own target's runs give it a value (not "not run")."""
    from pathlib import Path

    import yaml

    from polysusp.analysis.aggregate import build_rheology
    from polysusp.analysis.claims import claims_table
    from polysusp.analysis.fitting import fit_rheology
    from polysusp.analysis.synthetic import write_synthetic_campaign
    from polysusp.case import POLY_FAMILIES, Case

    repo = Path(__file__).resolve().parents[2]
    with open(repo / "config/config.yaml") as a, open(repo / "config/decide.yaml") as b:
        base, over = yaml.safe_load(a), yaml.safe_load(b)
    cfg = {**base, "simulation": {**base["simulation"], **over["simulation"]},
           "campaign": {**base["campaign"], **over["campaign"]}}
    paths = write_synthetic_campaign(cfg, tmp_path, noise=0.05)
    rheo = build_rheology(paths, tier="decide")
    keys = {r["key"] for r in claims_table(rheo, fit_rheology(rheo, min_points=3),
                                           deltas=tuple(cfg["campaign"]["claims"]["deltas"]))}
    poly = {c for c in cp.cases_of(cp.expand_campaign(cfg)) if Case.parse(c).family in POLY_FAMILIES}
    keys |= {f"predicted_phi_m_{c}" for c in poly}
    named = cp.claim_keys(cfg)
    assert len(named) >= 20
    assert set(named) <= keys, sorted(set(named) - keys)
    # and each is a row of the claims table of the runs its own target runs (claim_<key>),
    # the very row of the whole tier's table: a target leaves out no run the row reads
    full = {r["key"]: r for r in claims_table(rheo, fit_rheology(rheo, min_points=3),
                                              deltas=tuple(cfg["campaign"]["claims"]["deltas"]))}
    index = cp.job_index(cp.expand_campaign(cfg))
    differ = []
    for key in named:
        if key.startswith("predicted_phi_m_"):
            continue
        part = build_rheology([str(tmp_path / j.path) for j in cp.claim_runs(cfg, key, index)],
                              tier="decide")
        rows = claims_table(part, fit_rheology(part, min_points=3),
                            deltas=tuple(cfg["campaign"]["claims"]["deltas"]))
        row = {r["key"]: r for r in rows}.get(key)
        assert row is not None and row["verdict"] != "not run", key
        if not (row["our_value"] == pytest.approx(full[key]["our_value"], rel=1e-9)
                and row["error"] == pytest.approx(full[key]["error"], rel=1e-9)):
            differ.append(f"{key}: {row['our_value']} +- {row['error']} against "
                          f"{full[key]['our_value']} +- {full[key]['error']}")
    assert not differ, "\n".join(differ)
