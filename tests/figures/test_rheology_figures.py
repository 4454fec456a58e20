"""prepare() of figures 2, 3, 5, 7, 9: the plotted arrays are the dataset's values."""

import numpy as np
import pytest

from polysusp.figures import bidisperse_rheology, collapse, collapse_poly, eta_zeta, poly_rheology


def test_eta_zeta_points_are_dataset_values(rheology):
    p = eta_zeta.prepare(rheology, deltas=(2, 3, 4), phi=0.6)
    assert p["phi"] == 0.6
    c = p["curves"][3.0]
    assert np.all(np.diff(c["zeta"]) >= 0)
    for z, v, e, case in zip(c["zeta"], c["value"], c["err"], c["case"]):
        assert v == rheology["eta_r"].sel(case=case, phi=0.6).item()
        assert e == rheology["eta_r_err"].sel(case=case, phi=0.6).item()
        if case == "mono":
            assert z in (0.0, 1.0)
        else:
            assert z == rheology["zeta"].sel(case=case).item()
    assert list(c["case"]).count("mono") == 2
    assert len(c["zeta"]) == 5 + 2


def test_eta_zeta_drops_unsimulated_point(rheology):
    c = eta_zeta.prepare(rheology)["curves"][4.0]
    assert "bi_d4_z0.85" not in c["case"]
    assert np.all(np.isfinite(c["value"])) and np.all(np.isfinite(c["err"]))


def test_eta_zeta_missing_phi_and_delta_give_notes(rheology):
    p = eta_zeta.prepare(rheology, deltas=(2, 7), phi=0.64)
    assert p["phi"] == 0.6
    assert any("phi = 0.64" in n for n in p["notes"])
    assert any("delta = 7" in n for n in p["notes"])
    assert 7.0 not in p["curves"]


def test_bidisperse_rheology_four_quantities(rheology):
    p = bidisperse_rheology.prepare(rheology, delta=3)
    assert set(p["panels"]) == {"eta_r", "N1", "N2", "Pi"}
    assert sorted(p["panels"]["N2"]) == [0.5, 0.55, 0.58, 0.6]
    c = p["panels"]["Pi"][0.55]
    for case, v, e in zip(c["case"], c["value"], c["err"]):
        assert v == rheology["Pi"].sel(case=case, phi=0.55).item()
        assert e == rheology["Pi_err"].sel(case=case, phi=0.55).item()


def test_collapse_reduced_fraction_uses_fitted_phi_m(rheology, fits):
    p = collapse.prepare(rheology, fits, deltas=(2, 3, 4), zeta=0.65)
    assert [s["case"] for s in p["series"]] == ["mono", "bi_d2_z0.65", "bi_d3_z0.65",
                                               "bi_d4_z0.65"]
    for s in p["series"]:
        pm = fits["phi_m"].sel(case=s["case"]).item()
        np.testing.assert_array_equal(s["x"], s["phi"] / pm)
        np.testing.assert_array_equal(s["value"], rheology["eta_r"].sel(case=s["case"]).values)
        np.testing.assert_allclose(s["xerr"], s["phi"] / pm**2 * 0.003)


def test_maron_pierce_curve():
    assert collapse.maron_pierce(0.0) == 1.0
    assert collapse.maron_pierce(0.5) == pytest.approx(4.0)


def test_collapse_notes_missing_fit(rheology, fits):
    p = collapse.prepare(rheology, fits.drop_sel(case="bi_d2_z0.65"))
    assert any("bi_d2_z0.65: no Maron-Pierce fit" in n for n in p["notes"])


def test_collapse_poly_adds_one_curve_per_polydisperse_system(rheology, fits):
    """normal_a0.20's N2000 repeat has a whole fitted curve: it stands for its system
    (select.curve_of), drawn once; a repeat without a fit is not drawn."""
    p = collapse_poly.prepare(rheology, fits)
    cases = [s["case"] for s in p["series"]]
    assert "normal_a0.20_N2000" in cases and "lognormal_a0.30" in cases
    assert "normal_a0.20" not in cases
    unfitted = fits.copy()
    unfitted["phi_m"] = unfitted["phi_m"].where(unfitted["case"] != "normal_a0.20_N2000")
    cases = [s["case"] for s in collapse_poly.prepare(rheology, unfitted)["series"]]
    assert "normal_a0.20" in cases and "normal_a0.20_N2000" not in cases
    assert not any(c.startswith("eqbi") for c in cases)
    s = p["series"][cases.index("lognormal_a0.10")]
    assert s["alpha"] == 0.1
    np.testing.assert_array_equal(s["value"], rheology["eta_r"].sel(case="lognormal_a0.10"))


def test_poly_rheology_poly_and_equivalent(rheology):
    p = poly_rheology.prepare(rheology)
    pair = p["panels"][("N1", "lognormal")][0.58]
    assert pair["poly"]["case"][0] == "mono" and pair["poly"]["alpha"][0] == 0.0
    assert all(c.startswith("eqbi_lognormal") for c in pair["eqbi"]["case"][1:])
    assert "normal_a0.20_N2000" not in p["panels"][("eta_r", "normal")][0.6]["poly"]["case"]
    for case, a, v, e in zip(pair["eqbi"]["case"], pair["eqbi"]["alpha"], pair["eqbi"]["value"],
                             pair["eqbi"]["err"]):
        assert v == rheology["N1"].sel(case=case, phi=0.58).item()
        assert e == rheology["N1_err"].sel(case=case, phi=0.58).item()
        assert a == (0.0 if case == "mono" else rheology["alpha"].sel(case=case).item())
    assert p["notes"] == []


def test_poly_rheology_without_polydisperse_says_so(rheology):
    bi_only = rheology.sel(case=[c for c in rheology["case"].values if "normal" not in c])
    p = poly_rheology.prepare(bi_only)
    assert any("no normal runs" in n for n in p["notes"])
    assert any("no lognormal runs" in n for n in p["notes"])


def test_bidisperse_rheology_falls_back_to_available_delta(rheology):
    only2 = rheology.sel(case=[c for c in rheology["case"].values
                               if not c.startswith(("bi_d3", "bi_d4"))])
    p = bidisperse_rheology.prepare(only2, delta=3)
    assert p["delta"] == 2.0 and any("shown: delta = 2" in n for n in p["notes"])
    assert all(c.startswith("bi_d2") or c == "mono" for c in p["panels"]["eta_r"][0.6]["case"])


def test_collapse_poly_notes_unfitted_cases(rheology, fits):
    p = collapse_poly.prepare(rheology, fits.drop_sel(case=["normal_a0.05", "normal_a0.10",
                                                             "lognormal_a0.05"]))
    unfitted = [n for n in p["notes"] if n.startswith("no Maron-Pierce fit")]
    assert unfitted == ["no Maron-Pierce fit (not shown): normal_a0.05, normal_a0.10, "
                        "lognormal_a0.05"]
    assert "normal_a0.15" in [s["case"] for s in p["series"]]


def test_bidisperse_rheology_skips_phi_with_one_zeta(rheology):
    keep = [c for c in rheology["case"].values if not c.startswith("bi_d3")] + ["bi_d3_z0.65"]
    two = rheology.sel(case=keep + ["bi_d3_z0.35"])
    one = two.copy(deep=True)
    one["mask"].loc[{"case": "bi_d3_z0.35", "phi": 0.5}] = False
    p = bidisperse_rheology.prepare(one, delta=3)
    assert 0.5 not in p["panels"]["eta_r"] and 0.55 in p["panels"]["eta_r"]
    assert any("phi = 0.5 not drawn: fewer than 2 values of zeta" in n for n in p["notes"])


def _with_layering(rheology, case="mono", phi=0.6, value=20.0):
    """A copy whose layer_order is ~4 (disordered) everywhere except ``case`` at ``phi``."""
    ds = rheology.copy(deep=True)
    order = np.full((ds.sizes["case"], ds.sizes["phi"]), 4.0)
    ds["layer_order"] = (("case", "phi"), order)
    ds["layer_order"].loc[dict(case=case)] = np.where(np.isclose(ds["phi"], phi), value, 4.0)
    return ds


def test_layered_points_are_noted_on_every_figure_that_draws_them(rheology, fits):
    from polysusp.figures import (bidisperse_rheology, collapse, collapse_poly, eta_zeta,
                                  poly_rheology)

    ds = _with_layering(rheology)
    preps = {"eta_zeta": eta_zeta.prepare(ds), "bidisperse": bidisperse_rheology.prepare(ds),
             "collapse": collapse.prepare(ds, fits),
             "collapse_poly": collapse_poly.prepare(ds, fits), "poly": poly_rheology.prepare(ds)}
    for name, prep in preps.items():
        layered = [n for n in prep["notes"] if n.startswith("layered under shear")]
        assert len(layered) == 1, (name, prep["notes"])
        assert "mono at phi = 0.6 (S_y = 20)" in layered[0], (name, layered)
    # disordered everywhere, or no layer_order at all (old run files): no note
    for prep in (eta_zeta.prepare(_with_layering(rheology, value=4.0)), eta_zeta.prepare(rheology)):
        assert not any(n.startswith("layered") for n in prep["notes"])
    # a layered point at a phi the figure does not draw is not mentioned
    other = eta_zeta.prepare(_with_layering(rheology, phi=0.55))
    assert not any(n.startswith("layered") for n in other["notes"])


def test_collapse_draws_the_larger_box_of_a_system_with_its_n(rheology):
    """A fitted repeat of bi_d4_z0.65 with more particles is delta 4's curve, labelled with
    its N; the base case is not drawn beside it."""
    import xarray as xr

    from polysusp.analysis import synthetic

    extra = rheology.sel(case=["bi_d4_z0.65"]).assign_coords(case=["bi_d4_z0.65_N4000"])
    extra = extra.assign_coords(n_particles=("case", [4000.0]))
    ds = xr.concat([rheology, extra], dim="case")
    p = collapse.prepare(ds, synthetic.maron_pierce(ds))
    labels = {s["case"]: s["label"] for s in p["series"]}
    assert labels["bi_d4_z0.65_N4000"] == r"$\delta = 4$, $N = 4000$"
    assert "bi_d4_z0.65" not in labels and labels["bi_d2_z0.65"] == r"$\delta = 2$"
