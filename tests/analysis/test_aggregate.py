"""Aggregation of synthetic run files: values vs known truth, shapes, masks, attributes."""

import numpy as np
import pytest
import xarray as xr

from polysusp.analysis import aggregate as ag
from polysusp.analysis.synthetic import synthetic_radii, synthetic_truth, write_synthetic_run
from polysusp.errors import UserError


@pytest.fixture(scope="module")
def rheo(synthetic_campaign):
    files = [p for p, _ in synthetic_campaign.values()]
    return ag.build_rheology(files, tier="test", phis=[0.40, 0.50, 0.54, 0.56, 0.60])


def test_shapes_mask_and_nan_for_missing(rheo, synthetic_campaign):
    assert rheo.sizes["seed"] == 3 and rheo.sizes["phi"] == 5
    assert rheo["eta_r"].dims == ("case", "phi")
    assert rheo["eta_r_seed"].dims == ("case", "phi", "seed")
    # 0.54 was requested but never simulated: masked and NaN everywhere
    assert not rheo["mask"].sel(phi=0.54).any()
    assert np.isnan(rheo["eta_r"].sel(phi=0.54)).all()
    # bi_d2_z0.35 only at 0.6
    m = rheo["mask"].sel(case="bi_d2_z0.35").values
    assert m.tolist() == [False, False, False, False, True]
    assert int(rheo["mask"].sum()) == len({(c, p) for c, p, _ in synthetic_campaign})


def test_values_within_errors_of_truth(rheo, synthetic_campaign):
    """Three seeds per point: the error is their scatter with 2 degrees of freedom, so the
    t interval (4.5 errors) holds the truth in ~95 % of points, 2 errors in ~82 %."""
    from polysusp.stats import t_factor

    z, inside = [], []
    for (case, phi, seed), (_, truth) in synthetic_campaign.items():
        if seed != 1:
            continue
        for name in ("eta_r", "N2", "Pi", "eta_r_hyd"):
            v = float(rheo[name].sel(case=case, phi=phi))
            e = float(rheo[name + "_err"].sel(case=case, phi=phi))
            dof = float(rheo[name.removesuffix("_hyd") + "_dof"].sel(case=case, phi=phi))
            assert dof == 2.0
            z.append(abs(v - truth[name]) / e)
            inside.append(z[-1] < t_factor(dof))
    z = np.array(z)
    assert np.mean(inside) > 0.88  # errors are honest (not too small) ...
    assert 0.7 < np.mean(z < 2) < 0.95
    assert np.median(z) > 0.2  # ... and not absurdly large
    assert float(rheo["contact_number"].sel(case="mono", phi=0.6)) == pytest.approx(
        synthetic_truth("mono", 0.6)["contact_number"], rel=1e-3)


def test_case_coordinates(rheo):
    c = rheo.sel(case="bi_d4_z0.65")
    assert c["family"].item() == "bidisperse" and float(c["delta"]) == 4.0
    assert float(c["zeta"]) == 0.65
    eq = rheo.sel(case="eqbi_normal_a0.20")
    assert eq["family"].item() == "eqbi_normal"
    assert float(eq["alpha"]) == 0.2
    assert float(eq["delta"]) > 1.2 and 0.5 < float(eq["zeta"]) < 0.9
    assert float(rheo["n_particles"].sel(case="mono")) == 24
    assert rheo["family"].sel(case="lognormal_a0.30").item() == "lognormal"


def test_every_variable_has_units_and_long_name(rheo):
    for name, var in rheo.variables.items():
        if name in ("case",):
            continue
        assert "units" in var.attrs and "long_name" in var.attrs, name
    for key in ("tier", "error_method", "provenance"):
        assert key in rheo.attrs
    assert "blocks" in rheo.attrs["error_method"] and "seeds" in rheo.attrs["error_method"]


def test_roundtrip_netcdf(rheo, tmp_path):
    ag.write_dataset(rheo, tmp_path / "r.nc")
    back = xr.open_dataset(tmp_path / "r.nc")
    assert back["mask"].dtype == bool
    xr.testing.assert_allclose(back["eta_r"], rheo["eta_r"])


def test_particle_stress(synthetic_campaign):
    files = [p for (c, phi, s), (p, _) in synthetic_campaign.items()
             if phi == 0.6 and "normal" in c]
    ps = ag.build_particle_stress(files, tier="test")
    assert ps.attrs["phi"] == 0.6
    assert ps["radius"].dims == ("case", "particle") and ps.sizes["particle"] == 72
    a = ps["radius"].sel(case="normal_a0.20").values
    eta = synthetic_truth("normal_a0.20", 0.6)["eta_r"]
    np.testing.assert_allclose(ps["stress_hyd_xy"].sel(case="normal_a0.20"), 2 * a**3 * eta)
    # eta_hyd sums (over one seed) to 6 pi sum S_xy / V
    r = synthetic_radii("normal_a0.20", 24)
    vol = np.sum(4 / 3 * np.pi * r**3) / 0.6
    assert np.nansum(ps["eta_hyd"].sel(case="normal_a0.20").values[:24]) == pytest.approx(
        np.sum(2 * r**3 * eta) / vol)
    with pytest.raises(UserError, match="one phi"):
        ag.build_particle_stress([p for (c, phi, s), (p, _) in synthetic_campaign.items()
                                  if c == "mono"])


def test_pair_distribution_of_ideal_hard_cores(synthetic_campaign):
    files = [p for (c, phi, s), (p, _) in synthetic_campaign.items()
             if phi == 0.6 and c.startswith("bi_d2")]
    pd = ag.build_pair_distribution(files, tier="test")
    assert pd["g"].dims == ("case", "pair", "x", "y")
    assert list(pd["pair"].values) == ["ss", "ls", "ll"]
    assert pd["zeta"].sel(case="bi_d2_z0.50") == 0.5
    X, Y = np.meshgrid(pd.x, pd.y, indexing="ij")
    r = np.hypot(X, Y)
    g = pd["g"].sel(case="bi_d2_z0.50")
    # contact distances in small radii: ss 2, ls 1 + delta = 3, ll 2 delta = 4
    for pair, contact in (("ss", 2.0), ("ls", 3.0), ("ll", 4.0)):
        gp = g.sel(pair=pair).values
        assert np.all(gp[r < contact - 0.2] == 0)
        assert np.mean(gp[r > contact + 0.5]) == pytest.approx(1.0, abs=0.03)
    assert pd["x"].attrs["units"] == "small-particle radius"


def test_missing_variable_is_a_user_error(tmp_path):
    p = tmp_path / "case~mono/phi~0.50/seed~1.nc"
    write_synthetic_run(p, "mono", 0.5, 1, n_particles=10, strain=2.0)
    ds = xr.open_dataset(p).load().drop_vars("Pi")
    q = tmp_path / "x/case~mono/phi~0.50/seed~1.nc"
    q.parent.mkdir(parents=True)
    ds.to_netcdf(q)
    with pytest.raises(UserError, match="lacks Pi"):
        ag.build_rheology([str(q)])


def test_realised_zeta_of_small_bidisperse_samples():
    from polysusp.analysis.aggregate import case_coords

    r = synthetic_radii("bi_d4_z0.15", 24)  # one large sphere among 24
    c = case_coords("bi_d4_z0.15", r)
    assert c["zeta"] == 0.15
    big = r.max()
    assert c["zeta_realised"] == pytest.approx(big**3 / np.sum(r**3))
    assert np.isnan(case_coords("mono", np.ones(5))["zeta_realised"])


def test_correlation_time_is_reported(rheo):
    # synthetic series: AR(1) with tau = 0.05 strain sampled every 0.01 -> tau_int ~ 0.05
    tau = rheo["eta_r_tau"].sel(case="mono", phi=0.6)
    assert 0.02 < float(tau) < 0.09
    assert np.isnan(rheo["eta_r_tau"].sel(case="mono", phi=0.54))


def _layered_runs(tmp_path, orders, eta_scale=None) -> list[str]:
    """Synthetic mono phi = 0.6 run files, one per seed, with post-transient layer order
    ``orders[seed - 1]`` (50 during the transient) and eta_r scaled by ``eta_scale``."""
    files = []
    for seed, after in enumerate(orders, start=1):
        p = tmp_path / f"raw/case~mono/phi~0.60/seed~{seed}.nc"
        write_synthetic_run(p, "mono", 0.6, seed, n_particles=10, strain=3.0)
        ds = xr.open_dataset(p).load()
        late = ds["strain"].values >= ds.attrs["transient"] - 1e-9
        ds["layer_order"] = ("time", np.where(late, after, 50.0))  # transient value ignored
        if eta_scale is not None:
            ds["eta_r"] = ds["eta_r"] * eta_scale[seed - 1]
        q = tmp_path / f"case~mono/phi~0.60/seed~{seed}.nc"
        q.parent.mkdir(parents=True, exist_ok=True)
        ds.to_netcdf(q)
        files.append(str(q))
    return files


def test_layer_order_is_post_transient_mean_and_largest_over_averaged_seeds(tmp_path):
    rheo = ag.build_rheology(_layered_runs(tmp_path, (10.0, 12.0)))
    point = rheo.sel(case="mono", phi=0.6)
    assert float(point["layer_order"]) == pytest.approx(12.0)  # every run layered: all kept
    assert point["layer_order_seed"].values.tolist() == pytest.approx([10.0, 12.0])
    assert int(point["n_layered"]) == 0 and int(point["n_seeds"]) == 2
    assert rheo["layer_order"].attrs["units"] == "1"
    assert ag.layered_points(rheo) == [("mono", 0.6, pytest.approx(12.0))]
    # run files written before the series existed: NaN, no error, nothing left out
    old = ag.build_rheology([str(tmp_path / "raw/case~mono/phi~0.60/seed~1.nc")])
    assert np.isnan(float(old["layer_order"].sel(case="mono", phi=0.6)))
    assert int(old["n_layered"].sel(case="mono", phi=0.6)) == 0


def test_a_layered_run_leaves_the_mean_of_a_point_with_disordered_runs(tmp_path):
    orders, scale = (12.0, 3.0, 6.0, 2.5), (0.5, 1.0, 1.1, 0.9)  # 6.0: at the threshold
    files = _layered_runs(tmp_path, orders, scale)
    rheo = ag.build_rheology(files)
    point = rheo.sel(case="mono", phi=0.6)
    seeds = point["eta_r_seed"].values
    assert np.isfinite(seeds).all()  # the per-seed values keep the layered run
    assert float(point["eta_r"]) == pytest.approx(seeds[1:].mean())
    assert float(point["eta_r_err"]) == pytest.approx(seeds[1:].std(ddof=1) / np.sqrt(3))
    assert float(point["eta_r_dof"]) == 2.0  # three disordered seeds decide at phi 0.6
    assert int(point["n_seeds"]) == 3 and int(point["n_layered"]) == 1
    assert float(point["layer_order"]) == pytest.approx(6.0)
    assert ag.layered_points(rheo) == []
    # without the layered run the point is the same
    same = ag.build_rheology(files[1:]).sel(case="mono", phi=0.6)
    for name in ("eta_r", "eta_r_err", "N2", "Pi_err", "eta_r_dof"):
        assert float(point[name]) == pytest.approx(float(same[name]), rel=1e-12)
    # two disordered seeds left: no verdict at phi 0.6
    two = ag.build_rheology(files[:3]).sel(case="mono", phi=0.6)
    assert int(two["n_layered"]) == 1 and float(two["eta_r_dof"]) == 0.0


def test_rheology_carries_the_layering_threshold_and_the_runs_model(rheo):
    from polysusp.analysis.synthetic import MODEL_ATTRS
    from polysusp.sim.structure import LAYERED

    assert rheo.attrs[ag.LAYERED_ATTR] == LAYERED == ag.layered_threshold(rheo)
    params = {k: v for k, v in rheo.attrs.items() if k.startswith("param_")}
    assert params == {k: v for k, v in MODEL_ATTRS.items() if k not in ag.PER_RUN_PARAMETERS}
    assert params["param_mu"] == 0.2 and "param_kn" not in params


def test_layering_threshold_is_read_from_the_dataset(rheo):
    layered = rheo.assign(layer_order=(("case", "phi"), np.full(rheo["mask"].shape, 4.0)))
    assert ag.layered_points(layered) == []
    layered.attrs[ag.LAYERED_ATTR] = 3.0
    assert len(ag.layered_points(layered)) == int(rheo["mask"].sum())
    del layered.attrs[ag.LAYERED_ATTR]
    with pytest.raises(UserError, match="no layered_threshold attribute"):
        ag.layered_points(layered)


def _mono_runs(tmp_path, extra_attrs) -> list[str]:
    """Synthetic mono runs at phi 0.5, seeds 1.., with extra run-file attributes each."""
    paths = []
    for seed, extra in enumerate(extra_attrs, start=1):
        p = tmp_path / f"case~mono/phi~0.50/seed~{seed}.nc"
        write_synthetic_run(p, "mono", 0.5, seed, n_particles=24, strain=3.0, transient=0.5)
        if extra:
            with xr.open_dataset(p) as ds:
                ds = ds.load()
            ds.attrs.update(extra)
            ds.to_netcdf(p)
        paths.append(str(p))
    return paths


def test_runs_of_different_models_are_refused_kn_may_differ(tmp_path):
    paths = _mono_runs(tmp_path, ({}, {"param_kn": 2e4, "param_kt": 1e4}, {"param_mu": 1.0}))
    assert ag.build_rheology(paths[:2]).attrs["param_mu"] == 0.2  # kn, kt are per run
    with pytest.raises(UserError, match=r"disagree on model parameter mu: 0.2 in mono "
                                        r"phi=0.50 seed=1, 1.0 in mono phi=0.50 seed=3"):
        ag.build_rheology(paths)
    with pytest.raises(UserError, match="tc: 0.001 in a, not recorded in b"):
        ag.run_parameters([{"param_tc": 1e-3}, {}], ["a", "b"])
    assert ag.run_parameters([{"param_solver": "pcg"}] * 2, ["a", "b"]) == {"param_solver": "pcg"}


def test_per_run_cpu_and_wall_seconds_are_kept_per_seed(tmp_path):
    """cpu_seconds and wall_seconds of each run file (polysusp.sim.run) on (case, phi, seed),
    in seconds; NaN for a run file without them (written before they were recorded)."""
    paths = _mono_runs(tmp_path, ({"cpu_seconds": 12.5, "wall_seconds": 14.0, "n_attempts": 1},
                                  None))
    rheo = ag.build_rheology(paths, phis=[0.5, 0.6])
    for name, value in (("cpu_seconds", 12.5), ("wall_seconds", 14.0)):
        var = rheo[name]
        assert var.dims == ("case", "phi", "seed")
        assert var.attrs["units"] == "s" and "start" in var.attrs["long_name"]
        assert float(var.sel(case="mono", phi=0.5, seed=1)) == value
        assert np.isnan(var.sel(case="mono", phi=0.5, seed=2))
        assert np.isnan(var.sel(case="mono", phi=0.6)).all()  # not simulated
    from polysusp.sim.output import without_timing

    assert "cpu_seconds" not in without_timing(rheo)
