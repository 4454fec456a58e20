"""Selection by case coordinates (polysusp.analysis.select)."""

import math

import numpy as np
import pytest
import xarray as xr

from polysusp.analysis import select, synthetic
from polysusp.figures import select as fig_select


@pytest.fixture(scope="module")
def rheo():
    cases = synthetic.case_names(deltas=(2, 4), alphas_normal=(0.1, 0.2),
                                 alphas_lognormal=(0.3,))
    return synthetic.rheology(cases, missing=[("bi_d2_z0.35", 0.6)])


def with_repeat(ds: xr.Dataset, case: str, name: str, n: float, factor: float) -> xr.Dataset:
    """ds plus a copy of ``case`` named ``name`` with ``n_particles = n`` and values x factor
    (a finite-size repeat: same coordinates, more particles)."""
    extra = ds.sel(case=[case]).assign_coords(case=[name])
    extra = extra.assign_coords(n_particles=("case", [n]))
    for q in ("eta_r", "N2", "Pi"):
        extra[q] = extra[q] * factor
    return xr.concat([ds, extra], dim="case")


def test_one_function_for_figures_and_claims():
    assert fig_select.values is select.values and fig_select.simulated is select.simulated


def test_cases_by_coordinates(rheo):
    assert select.cases(rheo, "bidisperse", delta=2, zeta=0.65) == ["bi_d2_z0.65"]
    assert len(select.cases(rheo, "bidisperse", delta=4)) == 5
    assert select.one_case(rheo, "normal", alpha=0.2) == "normal_a0.20"
    assert select.one_case(rheo, "eqbi_lognormal", alpha=0.3) == "eqbi_lognormal_a0.30"
    assert select.one_case(rheo, "mono") == "mono"
    assert select.one_case(rheo, "normal", alpha=0.15) is None
    assert select.one_case(rheo, "bidisperse", delta=3) is None


def test_repeats_are_found_by_n_particles(rheo):
    # the synthetic grid has normal_a0.20_N2000 (n_particles 2000) next to normal_a0.20 (1000)
    assert select.repeats(rheo) == [("normal_a0.20_N2000", "normal_a0.20")]
    assert select.cases(rheo, "normal", alpha=0.2) == ["normal_a0.20"]
    assert select.cases(rheo, "normal", repeats=True, alpha=0.2) == [
        "normal_a0.20", "normal_a0.20_N2000"]
    assert select.cases(rheo, "normal", n_particles=2000) == ["normal_a0.20_N2000"]
    # the name plays no part: a repeat called anything is still a repeat
    ds = with_repeat(rheo, "mono", "reference_run", 4000.0, 1.0)
    assert ("reference_run", "mono") in select.repeats(ds)
    assert select.one_case(ds, "mono") == "mono"


def test_a_system_s_curve_is_its_fitted_case_with_the_most_particles(rheo):
    """A repeat with a fitted phi_m stands for its system (the larger box); one without (a
    single phi) does not; a system with no fitted case has no curve."""
    ds = with_repeat(rheo, "bi_d4_z0.65", "bi_d4_z0.65_N4000", 4000.0, 1.0)
    ds = with_repeat(ds, "bi_d2_z0.65", "bi_d2_z0.65_N4000", 4000.0, 1.0)
    pm = np.full(ds["case"].size, np.nan)
    cases = list(ds["case"].values)
    for c in ("bi_d4_z0.65", "bi_d4_z0.65_N4000", "bi_d2_z0.65"):
        pm[cases.index(c)] = 0.65
    fits = xr.Dataset({"phi_m": ("case", pm)}, coords={k: ds[k] for k in ds["case"].coords})
    assert select.curve_of(fits, "bi_d4_z0.65") == "bi_d4_z0.65_N4000"
    assert select.curve_of(fits, "bi_d4_z0.65_N4000") == "bi_d4_z0.65_N4000"
    assert select.curve_of(fits, "bi_d2_z0.65") == "bi_d2_z0.65"  # its repeat has no fit
    assert select.fitted_curves(fits, "bidisperse", zeta=0.65) == ["bi_d2_z0.65",
                                                                  "bi_d4_z0.65_N4000"]
    assert select.fitted_curves(fits, "normal") == []
    assert select.curve_of(fits.drop_vars("family"), "bi_d4_z0.65") == "bi_d4_z0.65"


def test_point(rheo):
    v, e = select.point(rheo, "mono", 0.6)
    assert v == pytest.approx(float(rheo["eta_r"].sel(case="mono", phi=0.6)))
    assert e == pytest.approx(float(rheo["eta_r_err"].sel(case="mono", phi=0.6)))
    assert select.point(rheo, "mono", 0.6 + 1e-9)[0] == v
    for case, phi in (("bi_d2_z0.35", 0.6), ("nonexistent", 0.6), (None, 0.6), ("mono", 0.57)):
        assert all(math.isnan(x) for x in select.point(rheo, case, phi))


def test_zeta_curve_one_point_per_zeta(rheo):
    c = select.zeta_curve(rheo, 2, 0.6)
    assert list(c["zeta"]) == [0.0, 0.15, 0.5, 0.65, 0.85, 1.0]  # 0.35 not simulated at 0.6
    assert list(c["case"][[0, -1]]) == ["mono", "mono"]
    assert np.all(np.diff(c["zeta"]) > 0)
    # a bidisperse repeat at zeta 0.65 with other values is left out, not drawn twice
    ds = with_repeat(rheo, "bi_d2_z0.65", "bi_d2_z0.65_N2000", 2000.0, 3.0)
    d = select.zeta_curve(ds, 2, 0.6)
    assert list(d["zeta"]) == list(c["zeta"])
    np.testing.assert_array_equal(d["value"], c["value"])
    assert select.zeta_curve(rheo, 2, 0.6, with_mono=False)["zeta"].tolist() == [
        0.15, 0.5, 0.65, 0.85]
    assert select.zeta_curve(rheo, 3, 0.6)["case"].tolist() == ["mono", "mono"]


def test_missing_coordinate_is_a_user_error(rheo):
    from polysusp.errors import UserError

    with pytest.raises(UserError, match="no case coordinate 'n_particles'"):
        select.cases(rheo.drop_vars("n_particles"), "mono")
