"""The phi_m(delta, zeta) map: nodes, exact at nodes, bounded between, errors outside."""

import math

import numpy as np
import pytest
import xarray as xr

from polysusp.analysis.phi_m_map import PhiMMap, build_map, leave_one_out_rms, map_nodes
from polysusp.errors import UserError

MONO, MONO_ERR = 0.62, 0.004


def fits(bi: dict, mono=(MONO, MONO_ERR), extra=()):
    """A maron_pierce.nc-like dataset: {case: (phi_m, err)} plus mono."""
    cases = ["mono", *bi, *extra]
    pm = [mono[0], *(v[0] for v in bi.values()), *(0.65 for _ in extra)]
    pe = [mono[1], *(v[1] for v in bi.values()), *(0.01 for _ in extra)]
    return xr.Dataset({"phi_m": ("case", np.array(pm, float)),
                       "phi_m_err": ("case", np.array(pe, float))}, coords={"case": cases})


def law(d, z):
    return MONO + 0.04 * (d - 1) * math.sin(math.pi * z) ** 2


BI = {f"bi_d{d:g}_z{z:.2f}": (law(d, z), 0.003)
      for d in (1.5, 2, 3, 4) for z in (0.15, 0.35, 0.5, 0.65, 0.85)}


def test_nodes_have_mono_on_the_edges():
    n = map_nodes(fits(BI, extra=["normal_a0.20", "bi_d2_z0.50_N2000"]))
    mono = n["case"] == "mono"
    assert set(n["case"][~mono]) == set(BI)  # poly and _N cases are not nodes
    assert np.all(n["phi_m"][mono] == MONO)
    edge = (n["delta"][mono] == 1) | np.isin(n["zeta"][mono], (0.0, 1.0))
    assert edge.all()
    assert {(d, z) for d, z in zip(n["delta"][mono], n["zeta"][mono]) if z in (0, 1)} == {
        (d, z) for d in (1, 1.5, 2, 3, 4) for z in (0.0, 1.0)}


def test_nan_fits_are_left_out_and_mono_is_required():
    bi = dict(BI)
    bi["bi_d2_z0.50"] = (math.nan, math.nan)
    n = map_nodes(fits(bi))
    assert "bi_d2_z0.50" not in n["case"]
    with pytest.raises(UserError, match="monodisperse"):
        map_nodes(fits(BI, mono=(math.nan, math.nan)))


def test_exact_at_nodes_with_zero_interpolation_error():
    m = PhiMMap.from_nodes(map_nodes(fits(BI)))
    assert m.loo_rms > 0
    for case, (pm, pe) in BI.items():
        d, z = case[4:].split("_z")
        r = m.evaluate(float(d), float(z))
        assert r["phi_m"] == pytest.approx(pm, abs=1e-12)
        assert r["interp_err"] == pytest.approx(0.0, abs=1e-12)
        assert r["phi_m_err"] == pytest.approx(pe, rel=1e-9)


def test_bounded_between_nodes_and_mono_on_edges():
    m = PhiMMap.from_nodes(map_nodes(fits(BI)))
    rng = np.random.default_rng(3)
    for d, z in zip(np.exp(rng.uniform(0, np.log(4), 300)), rng.uniform(0, 1, 300)):
        idx, _ = m.weights(d, z)
        r = m.evaluate(d, z)
        assert m.phi_m[idx].min() - 1e-12 <= r["phi_m"] <= m.phi_m[idx].max() + 1e-12
        assert r["phi_m_err"] >= r["fit_err"] > 0
        assert r["interp_err"] <= 1.5 * m.loo_rms + 1e-15
    assert m.evaluate(1.0, 0.4)["phi_m"] == pytest.approx(MONO)
    assert m.evaluate(2.5, 0.0)["phi_m"] == pytest.approx(MONO)
    # correlated mono nodes: on the delta = 1 edge the error is mono's, not smaller
    assert m.evaluate(1.0, 0.4)["fit_err"] == pytest.approx(MONO_ERR)


def test_linear_law_is_reproduced_between_nodes():
    # phi_m linear in (ln delta, zeta) on a single triangle is reproduced exactly
    nodes = {"delta": np.array([1.0, 4.0, 4.0]), "zeta": np.array([0.0, 0.0, 1.0]),
             "phi_m": np.array([0.60, 0.66, 0.70]), "phi_m_err": np.full(3, 0.01),
             "case": np.array(["a", "b", "c"])}
    m = PhiMMap.from_nodes(nodes, loo=False)
    # the plane through the nodes: 0.60 + 0.06 ln(delta)/ln(4) + 0.04 zeta
    for d, z in ((2.0, 0.3), (3.0, 0.7), (1.2, 0.05)):
        expect = 0.60 + 0.06 * math.log(d) / math.log(4) + 0.04 * z
        assert m.evaluate(d, z)["phi_m"] == pytest.approx(expect, abs=1e-12)


def test_outside_the_map_is_one_clear_line():
    m = PhiMMap.from_nodes(map_nodes(fits(BI)))
    with pytest.raises(UserError, match=r"outside the phi_m map \(delta 1-4") as exc:
        m.evaluate(6.0, 0.5)
    assert "\n" not in str(exc.value)


def test_leave_one_out_of_a_flat_map_is_zero():
    bi = {f"bi_d{d:g}_z{z:.2f}": (MONO, 0.003)
          for d in (2, 3) for z in (0.35, 0.65)}
    assert leave_one_out_rms(map_nodes(fits(bi))) == pytest.approx(0.0, abs=1e-12)


def test_build_map_dataset_and_amplitudes():
    from polysusp.analysis import synthetic as syn

    cases = ["mono"] + [f"bi_d{d:g}_z{z:.2f}" for d in (2, 3) for z in (0.35, 0.65)]
    rheo = syn.rheology(cases=cases, phis=(0.45, 0.5, 0.55, 0.58), n_seeds=4, seed=1)
    f = syn.maron_pierce(rheo)
    ds = build_map(f, rheo)
    assert ds.attrs["n_bidisperse_nodes"] == 4
    assert ds.attrs["phi_m_mono"] == pytest.approx(syn.synthetic_phi_m("mono"))
    # the synthetic law has N2 = AMPLITUDE["N2"] (1 - phi/phi_m)^-2 (Pi alike), 5 % noise
    assert ds.attrs["amp_N2"] == pytest.approx(abs(syn.AMPLITUDE["N2"]), rel=0.05)
    assert ds.attrs["amp_Pi"] == pytest.approx(syn.AMPLITUDE["Pi"], rel=0.05)
    grid = ds["phi_m_grid"].values
    assert np.nanmin(grid) >= ds["phi_m"].min() - 1e-12
    assert np.nanmax(grid) <= ds["phi_m"].max() + 1e-12
    m = PhiMMap.from_dataset(ds)
    assert m.loo_rms == pytest.approx(ds.attrs["loo_rms"])
    i, j = 20, 30
    d, z = ds["delta_grid"].values[i], ds["zeta_grid"].values[j]
    assert grid[i, j] == pytest.approx(m.evaluate(d, z)["phi_m"], abs=1e-12)


def test_nodes_found_by_coordinates_when_a_tier_runs_mono_at_another_n():
    """A tier that runs mono and delta = 1.5 at N = 400 only (cases mono_N400, ..._N400):
    with case coordinates they are the base cases and become nodes; a system with a repeat of
    its own fitted curve is one node, that of the larger box (select.curve_of)."""
    from polysusp.analysis import fitting, select, synthetic

    names = ["mono_N400", "bi_d1.5_z0.65_N400", "bi_d2_z0.65", "bi_d2_z0.65_N2000"]
    rheo = synthetic.rheology(cases=names, noise=0.02)
    fit = fitting.fit_rheology(rheo)
    assert select.mono_case(fit) == "mono_N400" and select.mono_case(rheo) == "mono_N400"
    n = map_nodes(fit)
    assert set(n["case"]) == {"mono", "bi_d1.5_z0.65_N400", "bi_d2_z0.65_N2000"}
    i = list(fit["case"].values).index("mono_N400")
    assert np.all(n["phi_m"][n["case"] == "mono"] == fit["phi_m"].values[i])
