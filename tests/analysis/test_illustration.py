"""polysusp.analysis.illustration: the choice of figure 1's runs and illustration.nc."""

import json

import numpy as np
import pytest
import xarray as xr

from polysusp.analysis import illustration as il
from polysusp.errors import UserError


def test_choose_runs_prefers_requested_then_nearest():
    runs = [("normal_a0.20", 0.6, 1), ("eqbi_normal_a0.20", 0.6, 1), ("normal_a0.10", 0.55, 1),
            ("eqbi_normal_a0.10", 0.55, 1), ("lognormal_a0.20", 0.6, 2)]
    c = il.choose_runs(runs, "normal", 0.2, 0.6)
    assert c["poly"] == ("normal_a0.20", 0.6, 1) and c["eqbi"] == ("eqbi_normal_a0.20", 0.6, 1)
    assert c["notes"] == [] and c["labels"] == (r"normal, $\alpha = 0.20$", "equivalent bidisperse")
    c = il.choose_runs(runs[2:], "normal", 0.2, 0.6)
    assert c["poly"] == ("normal_a0.10", 0.55, 1) and "not both in this tier" in c["notes"][0]
    with pytest.raises(UserError, match="equivalent bidisperse"):
        il.choose_runs(runs[-1:], "normal", 0.2, 0.6)


def test_choose_runs_takes_finite_size_repeats_last_and_other_families_before_them():
    runs = [("normal_a0.20_N2000", 0.6, 1), ("eqbi_normal_a0.20_N2000", 0.6, 1),
            ("lognormal_a0.30", 0.6, 1), ("eqbi_lognormal_a0.30", 0.6, 1)]
    c = il.choose_runs(runs, "normal", 0.2, 0.6)
    assert c["poly"] == ("lognormal_a0.30", 0.6, 1)
    assert c["labels"][0] == r"log-normal, $\alpha = 0.30$"
    c = il.choose_runs(runs[:2] + [("lognormal_a0.30", 0.6, 1)], "normal", 0.2, 0.6)
    assert c["poly"] == ("normal_a0.20_N2000", 0.6, 1)
    assert c["eqbi"] == ("eqbi_normal_a0.20_N2000", 0.6, 1)
    assert "normal_a0.20 at phi = 0.6 and its equivalent not both" in c["notes"][0]


def _runs(synthetic_campaign):
    return [synthetic_campaign[(c, 0.6, 1)][0] for c in ("normal_a0.20", "eqbi_normal_a0.20")]


def test_dataset_holds_the_runs_radii_snapshots_and_box(synthetic_campaign, tmp_path):
    choice = il.choose_runs(list(synthetic_campaign), "normal", 0.2, 0.6, seed=1)
    paths = _runs(synthetic_campaign)
    ds = il.build_illustration(*paths, choice, tier="test")
    path = tmp_path / "illustration.nc"
    ds.to_netcdf(path, engine="netcdf4")
    with xr.open_dataset(path) as back:
        panels, labels, notes = il.panels(back.load())
    assert labels == list(choice["labels"]) and notes == choice["notes"] == []
    for panel, run_path in zip(panels, paths):
        with xr.open_dataset(run_path) as run:
            np.testing.assert_array_equal(panel["radius"].values, run["radius"].values)
            np.testing.assert_array_equal(panel["snapshot_x"].values, run["snapshot_x"].values)
            np.testing.assert_array_equal(panel["snapshot_strain"].values,
                                          run["snapshot_strain"].values)
            np.testing.assert_array_equal(panel.attrs["box"], il.box_of(run))
    assert ds.attrs["poly_case"] == "normal_a0.20" and ds.attrs["eqbi_seed"] == 1
    assert json.loads(ds.attrs["notes"]) == []


def test_run_without_snapshots_or_box_is_a_user_error(synthetic_campaign, tmp_path):
    choice = il.choose_runs(list(synthetic_campaign), "normal", 0.2, 0.6, seed=1)
    poly, eqbi = _runs(synthetic_campaign)
    with xr.open_dataset(poly) as run:
        run = run.load()
    run.drop_vars(["snapshot_x"]).to_netcdf(tmp_path / "nosnap.nc")
    with pytest.raises(UserError, match="has no 'snapshot_x'"):
        il.build_illustration(str(tmp_path / "nosnap.nc"), eqbi, choice)
    nobox = run.copy()
    nobox.attrs = {k: v for k, v in run.attrs.items() if k != "box"}
    nobox.to_netcdf(tmp_path / "nobox.nc")
    with pytest.raises(UserError, match="no box attributes"):
        il.build_illustration(str(tmp_path / "nobox.nc"), eqbi, choice)
    with pytest.raises(UserError, match="rebuild it"):
        il.panels(xr.Dataset())
