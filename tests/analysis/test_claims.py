"""Claims table on synthetic data with known jamming fractions."""

import csv

import numpy as np
import pytest

from polysusp.analysis import aggregate as ag
from polysusp.analysis import claims, fitting
from polysusp.analysis.synthetic import synthetic_phi_m


@pytest.fixture(scope="module")
def rheo_fits(synthetic_campaign):
    rheo = ag.build_rheology([p for p, _ in synthetic_campaign.values()], tier="test")
    return rheo, fitting.fit_rheology(rheo)


def test_fits_recover_synthetic_phi_m(rheo_fits):
    _, fits = rheo_fits
    for case in ("mono", "bi_d2_z0.65", "bi_d4_z0.65", "normal_a0.20", "eqbi_lognormal_a0.30"):
        f = fits.sel(case=case)
        assert int(f["n_points"]) == 4
        assert abs(float(f["phi_m"]) - synthetic_phi_m(case)) < 4 * float(f["phi_m_err"]) + 1e-4
    # single-phi cases are not fitted
    assert np.isnan(fits["phi_m"].sel(case="bi_d2_z0.35"))
    assert fits.attrs["collapse_rms_log_residual"] < 0.05
    for v in fits.data_vars.values():
        assert "units" in v.attrs and "long_name" in v.attrs


def test_claims_rows_and_files(rheo_fits, tmp_path):
    rheo, fits = rheo_fits
    rows = claims.claims_table(rheo, fits)
    by = {r["claim"]: r for r in rows}
    zmin = by["zeta at the eta_r minimum, delta=4, phi=0.60"]
    # synthetic phi_m peaks at zeta = 0.65; grid 0.5, 0.65, 0.85 -> vertex near 0.65
    assert zmin["our_value"] == pytest.approx(0.65, abs=0.06)
    red = by["eta_r reduction from mono at the zeta minimum, delta=4, phi=0.60"]
    eta_mono = (1 - 0.6 / 0.62) ** -2
    eta_min = (1 - 0.6 / synthetic_phi_m("bi_d4_z0.65")) ** -2
    assert red["our_value"] == pytest.approx(1 - eta_min / eta_mono, abs=3 * red["error"] + 1e-3)
    # delta = 3 is absent in the fixture: its row exists with n/a
    assert by["zeta at the eta_r minimum, delta=3, phi=0.60"]["agrees"] == "n/a"
    # synthetic eqbi has the same phi_m as its polydisperse case: z is O(1) (noise only)
    eq = by["normal_a0.20 vs eqbi_normal_a0.20: eta_r difference (4 phi)"]
    assert eq["our_value"] < 4.0
    assert eq["agrees"] == ("yes" if eq["our_value"] <= 2 else "no")
    # synthetic normal_a0.05 differs from mono by 1 % in phi_m: many errors away
    assert by["normal_a0.05 eta_r within error of mono (4 phi)"]["agrees"] == "no"
    # synthetic phi_m: lognormal 0.3 -> 0.695 > normal 0.2 -> 0.66, so lower viscosity
    ln = by["lognormal_a0.30 below normal_a0.20 (similar a_max/a_min), phi=0.60"]
    assert ln["agrees"] == "yes" and ln["our_value"] > 5
    claims.write_claims(rows, tmp_path / "c.csv", tmp_path / "c.tex")
    with open(tmp_path / "c.csv") as fh:
        got = list(csv.DictReader(fh))
    assert list(got[0]) == list(claims.COLUMNS) and len(got) == len(rows)
    tex = (tmp_path / "c.tex").read_text()
    assert tex.startswith(r"\begin{tabular}") and r"eta\_r" in tex


def test_finite_size_rows(tmp_path):
    from polysusp.analysis.campaign import run_path
    from polysusp.analysis.synthetic import write_synthetic_run

    files = []
    for case, n in (("normal_a0.20", 30), ("normal_a0.20_N60", 60), ("mono", 30)):
        for phi in (0.5, 0.6):
            p = tmp_path / run_path(case, phi, 1, root="runs")
            write_synthetic_run(p, case, phi, 1, n_particles=n, strain=4.0, noise=0.03)
            files.append(str(p))
    rheo = ag.build_rheology(files)
    rows = {r["claim"]: r for r in claims.claims_table(rheo, fitting.fit_rheology(rheo))}
    row = rows["normal_a0.20_N60 vs normal_a0.20: eta_r difference at N=60 (2 phi)"]
    assert np.isfinite(row["our_value"]) and row["agrees"] in ("yes", "no")


def test_reduction_rows_caution_when_the_mono_reference_is_layered(rheo_fits):
    rheo, fits = rheo_fits
    name = "eta_r reduction from mono, normal_a0.20, phi=0.60"
    plain = {r["claim"]: r for r in claims.claims_table(rheo, fits)}[name]
    assert "layered" not in plain["criterion"]  # no layer_order (synthetic runs): no caution
    order = np.full((rheo.sizes["case"], rheo.sizes["phi"]), 4.0)
    layered = rheo.assign(layer_order=(("case", "phi"), order))
    by = {r["claim"]: r for r in claims.claims_table(layered, fits)}
    assert "layered" not in by[name]["criterion"]  # disordered: no caution
    layered["layer_order"].loc[dict(case="mono")] = np.where(
        np.isclose(layered["phi"], 0.6), 15.0, 4.0)
    by = {r["claim"]: r for r in claims.claims_table(layered, fits)}
    for claim in (name, "eta_r reduction from mono at the zeta minimum, delta=4, phi=0.60"):
        assert "mono reference is layered (S_y = 15)" in by[claim]["criterion"]
        assert by[claim]["our_value"] == plain["our_value"] or claim != name  # value unchanged
