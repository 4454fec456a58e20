"""Projection of claim errors onto tiers (polysusp.analysis.plan, polysusp claims-plan)."""

import math
from pathlib import Path

import pandas as pd
import pytest

from polysusp.analysis import plan
from polysusp.cli import main

REPO = Path(__file__).resolve().parents[2]


def test_budget_of_the_tiers():
    base = {"simulation": {"n_particles": 200, "strain": 4.0, "transient": 1.0, "seeds": [1]}}
    assert plan.budget(base) == 600.0
    paper = {"simulation": {"n_particles": 1000, "strain": 30.0, "transient": 2.0,
                            "seeds": [1, 2]}}
    assert plan.budget(paper) == 56000.0


def test_plan_projects_and_picks_the_first_tier():
    table = pd.DataFrame({"claim": ["a", "b", "c", "d", "e", "f"],
                          "verdict": ["inconclusive", "inconclusive", "reproduced", "not run",
                                      "inconclusive", "contradicted"],
                          "error": [0.2, 0.2, 0.01, math.nan, math.nan, 0.1],
                          "needed_error": [0.05, 0.001, 0.05, 0.1, 0.1, math.nan]})
    got = plan.plan(table, 100.0, {"x4": 400.0, "x16": 1600.0}).set_index("claim")
    assert got.loc["a", "factor"] == pytest.approx(16.0)
    assert got.loc["a", "error_x4"] == pytest.approx(0.1)
    assert got.loc["a", "error_x16"] == pytest.approx(0.05)
    assert got.loc["a", "decided_by"] == "x16"      # 0.05 <= 0.05 at 16 x the budget
    assert got.loc["b", "decided_by"] == ""         # needs 40000 x
    assert got.loc["c", "decided_by"] == "x4"
    assert got.loc["d", "decided_by"] == "not run"
    assert got.loc["e", "decided_by"] == "no error"
    assert got.loc["f", "decided_by"] == "in the null"
    text = plan.format_plan(got.reset_index())
    assert "x16" in text and text.count("\n") == 6


def test_plan_uses_the_error_that_decides_our_value():
    # the decide tier's zeta_min for delta 2: 0.545 +- 0.054 with needed_error 0.075 (centred
    # on the paper) is still inconclusive; from our value it needs 0.0275, 3.9 x the budget
    table = pd.DataFrame({"claim": ["zeta", "old"], "verdict": ["inconclusive"] * 2,
                          "error": [0.054, 0.054], "needed_error": [0.075, 0.075],
                          "decision_error": [0.0275, math.nan]})
    got = plan.plan(table, 100.0, {"x2": 200.0, "x4": 400.0}).set_index("claim")
    assert got.loc["zeta", "needed_error"] == pytest.approx(0.0275)
    assert got.loc["zeta", "factor"] == pytest.approx((0.054 / 0.0275) ** 2)
    assert got.loc["zeta", "decided_by"] == "x4"
    assert got.loc["old", "decided_by"] == "x2"      # without it: the paper-centred error


def test_claims_plan_command(tmp_path, capsys, monkeypatch):
    pd.DataFrame({"claim": ["zeta"], "verdict": ["inconclusive"], "error": [0.17],
                  "needed_error": [0.075]}).to_csv(tmp_path / "c.csv", index=False)
    monkeypatch.chdir(REPO)
    assert main(["claims-plan", str(tmp_path / "c.csv"), "--measured", "config/config.yaml",
                 "config/smoke.yaml"]) == 0
    out = capsys.readouterr().out
    # smoke: 50 x 0.4 x 1 = 20; default 200 x 3 x 1 = 600 (x30); paper 56000 (x2800)
    assert "measured budget 20 particle-strains" in out and "default 600 (x30)" in out
    assert "paper 56000 (x2.8e+03)" in out
    line = out.splitlines()[-1]
    assert line.endswith("zeta") and "default" in line  # 0.17 / sqrt(30) = 0.031 <= 0.075


def test_claims_plan_errors_are_one_line(tmp_path, capsys):
    assert main(["claims-plan", str(tmp_path / "none.csv"), "--measured", "x.yaml"]) == 2
    assert "does not exist" in capsys.readouterr().err
    pd.DataFrame({"claim": ["a"], "agrees": ["yes"]}).to_csv(tmp_path / "old.csv", index=False)
    assert main(["claims-plan", str(tmp_path / "old.csv"), "--measured",
                 str(REPO / "config/config.yaml")]) == 2
    assert "lacks columns" in capsys.readouterr().err


def test_claims_plan_cpu_from_the_runs_behind_each_claim(tmp_path, capsys):
    """--runs: a claim needs factor x the CPU of the runs of the groups naming it (at least
    once that CPU); a claim without its own groups, factor x the whole tier's."""
    import numpy as np
    import xarray as xr
    import yaml

    from polysusp.analysis.campaign import expand_campaign

    cfg = {"simulation": {"n_particles": 100, "strain": 4.0, "transient": 1.0, "seeds": [1]},
           "campaign": {"groups": [
               {"name": "mono", "mono": True, "phi": [0.5, 0.6], "claims": ["phi_m_mono"]},
               {"name": "poly", "normal": {"alpha": [0.2]}, "phi": [0.6]}]}}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    for j in expand_campaign(cfg):
        path = tmp_path / "results" / j.path.removeprefix("results/")
        path.parent.mkdir(parents=True, exist_ok=True)
        xr.Dataset({"x": ("t", np.zeros(2))}, attrs={"cpu_seconds": 900.0}).to_netcdf(path)
    pd.DataFrame({"key": ["phi_m_mono", "other"], "claim": ["mono phi_m", "other"],
                  "verdict": ["inconclusive"] * 2, "error": [0.02, 0.01],
                  "needed_error": [0.01, 0.02]}).to_csv(tmp_path / "t.csv", index=False)
    assert main(["claims-plan", str(tmp_path / "t.csv"), "--measured", str(tmp_path / "c.yaml"),
                 "--runs", str(tmp_path / "results")]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "core-h" in lines[1]
    got = {ln.split()[-1]: ln for ln in lines[2:-1]}
    assert " 2 " in got["phi_m"] + " "      # 4 x 1800 s = 2.0 core-hours
    assert "0.75" in got["other"]          # max(0.25, 1) x 2700 s
    assert lines[-1] == "CPU measured on: not recorded: 3 runs"
    assert main(["claims-plan", str(tmp_path / "t.csv"), "--measured", str(tmp_path / "c.yaml"),
                 "--runs", str(tmp_path / "nowhere")]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_rows_without_degrees_of_freedom_need_seeds_not_only_error():
    """A row of dof 0 (a point with too few seeds at phi >= 0.58) is decided only by a tier
    giving its points MIN_SEEDS seeds, however small its projected error."""
    table = pd.DataFrame({"claim": ["z", "w"], "key": ["zeta", "wide"],
                          "verdict": ["inconclusive"] * 2, "error": [0.02, 0.02],
                          "needed_error": [0.05, 0.05], "dof": [0.0, 12.0]})
    tiers = {"one_seed": 600.0, "three_seeds": 600.0}
    got = plan.plan(table, 600.0, tiers).set_index("claim")
    assert got.loc["z", "decided_by"] == "needs seeds"   # seeds unknown: not decidable
    assert got.loc["w", "decided_by"] == "one_seed"
    per = {"one_seed": {"zeta": (600.0, 1)}, "three_seeds": {"zeta": (1800.0, 3)}}
    got = plan.plan(table, 600.0, tiers, claim_budgets=per).set_index("claim")
    assert got.loc["z", "decided_by"] == "three_seeds"
    assert got.loc["z", "error_three_seeds"] == pytest.approx(0.02 / math.sqrt(3))
    per = {"three_seeds": {"zeta": (0.0, 0)}}                # a tier that does not run it
    got = plan.plan(table, 600.0, {"three_seeds": 600.0}, claim_budgets=per).set_index("claim")
    assert math.isinf(got.loc["z", "error_three_seeds"])
    assert got.loc["z", "decided_by"] == ""


def test_claim_budget_is_the_least_run_point_of_the_groups_naming_it():
    cfg = {"simulation": {"n_particles": 100, "strain": 4.0, "transient": 1.0, "seeds": [1]},
           "campaign": {"groups": [
               {"name": "mono", "mono": True, "phi": [0.6], "n_particles": 400,
                "seeds": [1, 2, 3], "claims": ["r"]},
               {"name": "poly", "normal": {"alpha": [0.2]}, "phi": [0.6], "seeds": [1, 2],
                "target_error": 0.05, "max_strain": 9.0, "claims": ["r"]},
               {"name": "other", "lognormal": {"alpha": [0.3]}, "phi": [0.6]}]}}
    assert plan.claim_budget(cfg, "r") == (2 * 100 * (9.0 - 1.0), 2)  # poly: 2 seeds to cap 9
    assert plan.claim_budget(cfg, "unplanned") == (0.0, 0)             # tier plans by claims
    plain = {"simulation": cfg["simulation"]}
    assert plan.claim_budget(plain, "r") == (300.0, 1)                 # tier-wide


def test_a_claim_measured_on_its_own_groups_projects_onto_the_same_groups_unchanged():
    table = pd.DataFrame({"claim": ["e"], "key": ["eq"], "verdict": ["inconclusive"],
                          "error": [0.06], "needed_error": [0.05], "dof": [6.0]})
    per = {"same": {"eq": (12000.0, 4)}, "twice": {"eq": (24000.0, 4)}}
    got = plan.plan(table, 1800.0, {"same": 1800.0, "twice": 3600.0}, claim_budgets=per,
                    measured_budgets={"eq": 12000.0}).set_index("claim")
    assert got.loc["e", "error_same"] == pytest.approx(0.06)
    assert got.loc["e", "error_twice"] == pytest.approx(0.06 / math.sqrt(2))
    assert got.loc["e", "decided_by"] == "twice"
