"""Claims table: every verdict reached for every claim type on synthetic data with known truth.

Worlds (``polysusp.analysis.synthetic.rheology`` with a chosen phi_m law and noise 0, then
chosen error bars, optionally scattered by them): ``paper`` has the paper's numbers
(everything reproduced), ``anti`` contradicts each statement, ``noisy`` is the paper world
with error bars too large to decide anything (everything inconclusive), and dropping cases
leaves rows not run.
"""

import csv
import math
from collections import Counter

import numpy as np
import pandas as pd
import pytest

from polysusp.analysis import aggregate as ag
from polysusp import stats
from polysusp.analysis import claims, fitting, synthetic
from polysusp.analysis.synthetic import synthetic_phi_m
from polysusp.analysis.verdict import VERDICTS, Criterion

CASES = synthetic.case_names(alphas_normal=(0.05, 0.10, 0.20),
                             alphas_lognormal=(0.05, 0.10, 0.30))
PHIS = (0.45, 0.5, 0.55, 0.6)
ETA_MONO = (1 - 0.6 / 0.624) ** -2


def bump(z, z0):
    """1 at z0, 0 at z = 0 and 1 (smooth, one maximum)."""
    return (z / z0) ** (2 * z0) * ((1 - z) / (1 - z0)) ** (2 * (1 - z0))


def phi_m_for_reduction(r):
    """phi_m whose Maron-Pierce eta_r at phi 0.6 is (1 - r) x the mono one."""
    return 0.6 / (1 - ((1 - r) * ETA_MONO) ** -0.5)


def paper_law(c):
    """The paper: mono 0.624; bidisperse minimum at zeta 0.67 deepening with delta (95 %
    at delta 4); normal 0.2 and log-normal 0.3 reduce eta_r by 0.50 and 0.75; alpha <= 0.1
    and the equivalent systems and N repeats equal to their references."""
    f = c["family"]
    if f == "mono":
        return 0.624
    if f == "bidisperse":
        peak = phi_m_for_reduction({2: 0.6, 3: 0.8, 4: 0.95}[int(c["delta"])])
        return 0.624 + (peak - 0.624) * bump(c["zeta"], 0.67)
    if c["alpha"] <= 0.1 + 1e-9:
        return 0.624
    return phi_m_for_reduction(0.75 if "lognormal" in f else 0.50)


def anti_law(c):
    """Every statement wrong: mono 0.66, minimum at zeta 0.3 and shallower at larger delta,
    no reduction by polydispersity (log-normal above normal), small alpha, equivalents and N
    repeats all 3-5 % off in phi_m."""
    f = c["family"]
    if f == "mono":
        return 0.66
    if f == "bidisperse":
        peak = {2: 0.70, 3: 0.68, 4: 0.665}[int(c["delta"])]
        return 0.66 + (peak - 0.66) * bump(c["zeta"], 0.3)
    base = 0.70 if c["alpha"] <= 0.1 + 1e-9 else (0.66 if "lognormal" not in f else 0.655)
    return base + (0.03 if f.startswith("eqbi") or c["n_particles"] > 1000 else 0.0)


def world(law, rel_err, scatter_seed=None, zigzag=0.0, cases=CASES):
    """Exact Maron-Pierce means (x exp(+-zigzag) alternating over phi: no collapse) with
    relative errors ``rel_err``; ``scatter_seed``: means drawn log-normally with that spread
    and errors rel_err x the drawn value (as measured errors scale)."""
    ds = synthetic.rheology(cases, PHIS, n_seeds=2, noise=0.0, phi_m=law)
    rng = np.random.default_rng(scatter_seed)
    wiggle = np.exp(zigzag * (-1.0) ** np.arange(len(PHIS)))
    for q in ("eta_r", "N1", "N2", "Pi"):
        v = ds[q].values * wiggle[None, :]
        if scatter_seed is not None:
            v = v * np.exp(rel_err * rng.standard_normal(v.shape) - rel_err**2 / 2)
        ds[q] = (("case", "phi"), v, ds[q].attrs)
        ds[q + "_err"] = (("case", "phi"), rel_err * np.abs(v), ds[q + "_err"].attrs)
    return ds


def table(ds, **kw):
    return {r["claim"]: r for r in claims.claims_table(ds, fitting.fit_rheology(ds), **kw)}


def verdicts(rows):
    return Counter(r["verdict"] for r in rows.values())


@pytest.fixture(scope="module")
def paper_rows():
    return table(world(paper_law, 0.002))


def test_paper_world_everything_reproduced(paper_rows):
    rows = paper_rows
    assert verdicts(rows) == {"reproduced": 34}, {k: r["verdict"] for k, r in rows.items()}
    for d in (2, 3, 4):
        assert rows[f"zeta at the eta_r minimum, delta={d}, phi=0.60"]["our_value"] == \
            pytest.approx(0.67, abs=0.03)
    got = {k: rows[k]["our_value"] for k in rows if "reduction from mono" in k}
    assert got == pytest.approx({
        "eta_r reduction from mono at the zeta minimum, delta=4, phi=0.60": 0.95,
        "eta_r reduction from mono, normal_a0.20, phi=0.60": 0.50,
        "eta_r reduction from mono, lognormal_a0.30, phi=0.60": 0.75}, abs=0.01)
    assert rows["Maron-Pierce phi_m of the monodisperse suspension"]["our_value"] == \
        pytest.approx(0.624, abs=1e-4)


def test_anti_world_everything_contradicted():
    rows = table(world(anti_law, 0.002, zigzag=0.3))
    assert verdicts(rows) == {"contradicted": 34}, {k: r["verdict"] for k, r in rows.items()}
    assert rows["zeta at the eta_r minimum, delta=2, phi=0.60"]["our_value"] == \
        pytest.approx(0.3, abs=0.03)


def test_noisy_world_everything_inconclusive():
    """Errors of 150 % of eta_r around the paper's means: nothing can be decided."""
    rows = table(world(paper_law, 1.5))
    assert verdicts(rows) == {"inconclusive": 34}, {k: r["verdict"] for k, r in rows.items()}
    for r in rows.values():
        assert r["error"] > r["needed_error"] or not math.isfinite(r["needed_error"])


def test_noisy_scattered_worlds_rarely_decide():
    """Means drawn with their (100 %) errors: a 2-sigma interval misses a true value in ~5 %
    of rows, so a few contradictions by chance, never a systematic one; reproduced only
    where the effect is large enough to show through (reductions of 0.75-0.95)."""
    got = Counter()
    for seed in range(3):
        rows = table(world(paper_law, 1.0, seed))
        got.update(r["verdict"] for r in rows.values())
        assert {k for k, r in rows.items() if r["verdict"] == "reproduced"} <= {
            "eta_r reduction from mono at the zeta minimum, delta=4, phi=0.60",
            "eta_r reduction from mono, lognormal_a0.30, phi=0.60"}
    assert got["contradicted"] <= 0.05 * 3 * 34 and got["inconclusive"] >= 0.9 * 3 * 34


def test_missing_data_not_run():
    keep = ["mono", *(c for c in CASES if c.startswith("bi_d2"))]
    ds = world(paper_law, 0.002, cases=keep)
    rows = table(ds)
    not_run = {k for k, r in rows.items() if r["verdict"] == "not run"}
    assert not_run == {
        "zeta at the eta_r minimum, delta=3, phi=0.60",
        "zeta at the eta_r minimum, delta=4, phi=0.60",
        "minimum eta_r falls with delta (2, 3, 4), phi=0.60",
        "eta_r reduction from mono at the zeta minimum, delta=4, phi=0.60",
        "eta_r reduction from mono, normal_a0.20, phi=0.60",
        "eta_r reduction from mono, lognormal_a0.30, phi=0.60",
        "lognormal_a0.30 below normal_a0.20 (similar a_max/a_min), phi=0.60",
        "normal_a0.05 eta_r within error of mono", "normal_a0.10 eta_r within error of mono",
        "lognormal_a0.05 eta_r within error of mono", "lognormal_a0.10 eta_r within error of mono",
        "phi_m rises with delta at zeta=0.65"}
    assert not any(" vs " in k for k in rows)  # no pairs in the data: no pair rows
    for r in (rows[k] for k in not_run):
        assert math.isnan(r["our_value"])
    # no fitted phi_m (one phi per case): the collapse cannot be computed
    one_phi = ds.isel(phi=[3])
    row = table(one_phi)["collapse of eta_r on phi/phi_m: excess variance of ln eta_r about "
                         "(1 - phi/phi_m)^-2"]
    assert row["verdict"] == "not run"


def test_zeta_min_rests_on_the_bidisperse_points_alone(paper_rows):
    """Without the monodisperse runs the vertex is the same and still decided; the reduction
    at the minimum, a ratio to mono, is not run."""
    rows = table(world(paper_law, 0.002, cases=[c for c in CASES if c != "mono"]))
    for d in (2, 3, 4):
        key = f"zeta at the eta_r minimum, delta={d}, phi=0.60"
        assert rows[key]["verdict"] == "reproduced"
        assert rows[key]["our_value"] == paper_rows[key]["our_value"]
    assert rows["eta_r reduction from mono at the zeta minimum, delta=4, phi=0.60"][
        "verdict"] == "not run"


def test_every_row_states_null_criterion_and_needed_error(paper_rows):
    for r in paper_rows.values():
        assert set(r) == set(claims.COLUMNS) and r["verdict"] in VERDICTS
        assert r["null"] and "reproduced if our interval (2 sigma, Student t)" in r["criterion"]
    needed = {k: r["needed_error"] for k, r in paper_rows.items()}
    assert needed["zeta at the eta_r minimum, delta=2, phi=0.60"] == pytest.approx(0.075)
    assert needed["eta_r reduction from mono, normal_a0.20, phi=0.60"] == pytest.approx(0.25)
    assert needed["normal_a0.05 eta_r within error of mono"] == pytest.approx(
        math.log(1.1) / 2)


def test_zeta_min_error_is_calibrated():
    """ln eta_r a parabola with its minimum at 0.62 between grid points: noise-free the
    vertex is exact; with noise the reported error matches the scatter of the estimate."""
    z = np.array([0.0, 0.15, 0.35, 0.5, 0.65, 0.85, 1.0])
    cases = ["mono", "a", "b", "c", "d", "e", "mono"]
    y = 3.0 + 4.0 * (z - 0.62) ** 2
    y[[0, -1]] = 5.0
    best, err, dof, (lo, hi) = claims.zeta_min(z, np.exp(y), np.zeros(z.size), cases)
    assert best == pytest.approx(0.62, abs=1e-12) and err < 1e-12 and dof == math.inf
    assert lo == pytest.approx(best) and hi == pytest.approx(best)
    rng = np.random.default_rng(5)
    est, errs = [], []
    for _ in range(150):
        noisy = y + 0.03 * rng.standard_normal(z.size)
        noisy[-1] = noisy[0]  # mono: one measurement at both ends
        b, e, _, _ = claims.zeta_min(z, np.exp(noisy), 0.03 * np.exp(noisy), cases,
                                     n_draws=1000)
        est.append(b), errs.append(e)
    assert np.mean(errs) == pytest.approx(np.std(est), rel=0.3)
    assert np.mean(est) == pytest.approx(0.62, abs=0.02)


def _collapse_world(rel_err, dof, zigzag=0.1):
    """The paper world with ln eta_r x exp(+-zigzag) over phi (a known spread about the
    curve) and point errors rel_err with ``dof`` degrees of freedom."""
    ds = world(paper_law, rel_err, zigzag=zigzag)
    ds["eta_r_dof"] = (("case", "phi"), np.full(ds["eta_r"].shape, float(dof)))
    return ds, fitting.fit_rheology(ds)


def test_collapse_is_over_the_curves_the_paper_collapses():
    """Figures 5b and 7: bidisperse at zeta 0.65 and the polydisperse suspensions; a
    monodisperse curve or a bidisperse one at another zeta far off the curve moves nothing."""
    ds, fits = _collapse_world(0.01, 10)
    got = claims.collapse_cases(fits)  # a repeat with a whole curve stands for its system
    assert got == ["bi_d2_z0.65", "bi_d3_z0.65", "bi_d4_z0.65", "normal_a0.05", "normal_a0.10",
                   "normal_a0.20_N2000", "lognormal_a0.05", "lognormal_a0.10", "lognormal_a0.30"]
    base = claims.collapse_spread(claims.Inputs(ds, fits)).value
    off = ds.copy()
    off["eta_r"] = off["eta_r"].where(~off["case"].isin(["mono", "bi_d2_z0.35"]),
                                      off["eta_r"] * np.exp([[0.0, 0.5, -0.5, 1.0]]))
    assert claims.collapse_spread(claims.Inputs(off, fits)).value == pytest.approx(base)


def test_collapse_of_undecidable_points_has_a_value_but_no_verdict():
    """Points with 0 degrees of freedom (too few independent samples): the excess is still
    computed, over all of them, with 0 degrees of freedom, so it decides nothing."""
    ds, fits = _collapse_world(0.04, 0.0)
    est = claims.collapse_excess(claims.Inputs(ds, fits))
    assert math.isfinite(est.value) and math.isfinite(est.error) and est.dof == 0.0
    assert claims.collapse_claim().row(claims.Inputs(ds, fits))["verdict"] == "inconclusive"


@pytest.mark.parametrize("dof", [math.inf, 2.0])
def test_collapse_error_covers_the_known_spread(dof):
    """Known truth: ln eta_r off the curve by +-0.1 alternating (an excess about 0.01 after
    the refit), measured 150 times with 4 % errors (their own estimates, chi^2 with ``dof``,
    as from 3 seeds): the value is unbiased and value +- t err covers the truth in about
    95 % of the trials (the error is the noise's, not the scatter of the residuals)."""
    ds, fits = _collapse_world(1e-6, math.inf)
    truth = claims.collapse_spread(claims.Inputs(ds, fits), n_draws=10).value
    assert 0.005 < truth < 0.012
    rng = np.random.default_rng(3)
    s = 0.04
    values, covered = [], 0
    for _ in range(150):
        noisy = ds.copy()
        noisy["eta_r"] = ds["eta_r"] * np.exp(s * rng.standard_normal(ds["eta_r"].shape))
        chi = 1.0 if math.isinf(dof) else rng.chisquare(dof, ds["eta_r"].shape) / dof
        noisy["eta_r_err"] = noisy["eta_r"] * s * np.sqrt(chi)
        noisy["eta_r_dof"] = (("case", "phi"), np.full(ds["eta_r"].shape, dof))
        est = claims.collapse_spread(claims.Inputs(noisy, fits), n_draws=200)
        values.append(est.value)
        covered += abs(est.value - truth) <= stats.t_factor(est.dof) * est.error
    assert np.mean(values) == pytest.approx(truth, abs=3 * np.std(values) / math.sqrt(150))
    assert 0.88 <= covered / 150 <= 0.99


def test_vertex_fit_on_a_fine_grid_halves_the_scatter_with_a_bounded_bias():
    """The decide tier's grid (0.35, 0.45-0.75 by 0.05, 0.85, mono ends), ln eta_r with
    curvature 8 and 5 % noise per point: the window fit's vertex scatters half as much as
    the three-point parabola's; a strong cubic part (c3 / c2 = 2) shifts it by less than
    0.02, under half the paper's tolerance of 0.05."""
    z = np.r_[0.0, 0.35, np.arange(0.45, 0.76, 0.05), 0.85, 1.0]
    rng = np.random.default_rng(1)
    for c3, bias in ((0.0, 0.003), (16.0, 0.02)):
        y = 5.0 + 8.0 * (z - 0.62) ** 2 + c3 * (z - 0.62) ** 3
        y[[0, -1]] = 6.5
        noisy = y + 0.05 * rng.standard_normal((4000, z.size))
        noisy[:, -1] = noisy[:, 0]
        fit = claims.vertices(z, noisy)
        three = claims.vertices(z, noisy, window=0.0)
        assert fit.std() < 0.55 * three.std()
        assert abs(fit.mean() - 0.62) < bias
        assert claims.vertices(z, y)[0] == pytest.approx(0.62, abs=bias)  # noise-free
    # and zeta_min's error is the scatter of its value there
    cases = ["mono", *(f"c{k}" for k in range(z.size - 2)), "mono"]
    y = 5.0 + 8.0 * (z - 0.62) ** 2
    y[[0, -1]] = 6.5
    est, errs = [], []
    for _ in range(150):
        noisy = y + 0.05 * rng.standard_normal(z.size)
        noisy[-1] = noisy[0]
        b, e, _, _ = claims.zeta_min(z, np.exp(noisy), 0.05 * np.exp(noisy), cases,
                                     n_draws=1000)
        est.append(b), errs.append(e)
    assert np.mean(errs) == pytest.approx(np.std(est), rel=0.3)


def test_zeta_min_error_reaches_a_second_mode():
    """The smoke-tier curve at delta 2 (phi 0.6): lowest at 0.35 with a 3 % error, 0.65 above
    it by 1.5 of its 31 % error. About 7 % of redrawn curves are lowest at 0.65: the 2-sigma
    interval must reach there (a standard deviation of the draws, 0.09, would stop at 0.5)."""
    z = np.array([0.0, 0.15, 0.35, 0.5, 0.65, 0.85, 1.0])
    cases = ["mono", "a", "b", "c", "d", "e", "mono"]
    v = np.array([497.3, 281.2, 117.4, 312.9, 185.3, 337.5, 497.3])
    e = np.array([213.5, 26.5, 3.9, 38.5, 56.8, 34.7, 213.5])
    best, err, dof, interval = claims.zeta_min(z, v, e, cases)
    assert best == pytest.approx(0.32, abs=0.01)
    assert interval[1] >= 0.6
    assert Criterion((0.65, 0.70), ((-math.inf, 0.5), (1.0, math.inf)), tol=0.05).verdict(
        best, err, dof, interval) == "inconclusive"
    # with 2 degrees of freedom per point the t tails put the interval further out
    wide = claims.zeta_min(z, v, e, cases, dof=np.full(z.size, 2.0))
    assert wide[3][1] >= interval[1] and wide[2] == math.inf
    assert claims.zeta_min(z, v, e, cases, dof=np.r_[0.0, np.full(6, 5.0)])[2] == 0.0


def test_zeta_min_flat_curve_reaches_the_null():
    z = np.array([0.0, 0.15, 0.35, 0.5, 0.65, 0.85, 1.0])
    cases = ["mono", "a", "b", "c", "d", "e", "mono"]
    v = np.full(z.size, 100.0)
    v[3] = 99.0  # lowest at 0.5 by 1 %, errors 10 %
    best, err, dof, interval = claims.zeta_min(z, v, 10.0 * np.ones(z.size), cases)
    assert err > 0.2
    assert Criterion((0.65, 0.70), ((-math.inf, 0.5), (1.0, math.inf)), tol=0.05).verdict(
        best, err, dof, interval) == "inconclusive"
    # a curve rising away from mono: the minimum is at the end, zeta = 0, exactly
    assert claims.zeta_min(z, 100 + 10 * np.sin(np.pi * z), 0.1 * np.ones(z.size), cases)[:2] \
        == (0.0, 0.0)


def test_reduction_error():
    r, e, d = claims.reduction(50.0, 0.5, 100.0, 1.0)  # 1 % errors: first order
    assert r == 0.5 and e == pytest.approx(0.5 * math.hypot(0.01, 0.01), rel=0.02)
    assert d == math.inf
    assert claims.reduction(50.0, 0.5, 100.0, 1.0, 4, 4)[2] == pytest.approx(8.0)
    assert claims.reduction(50.0, 0.5, 100.0, 1.0, 0, 4)[2] == 0.0
    r, e, _ = claims.reduction(50.0, 50.0, 100.0, 100.0)  # 100 %: the interval covers ln(v/vm)
    sigma = math.sqrt(2.0)
    lo, hi = 1 - 0.5 * math.exp(2 * sigma), 1 - 0.5 * math.exp(-2 * sigma)
    assert r - 2 * e == pytest.approx(lo) and r + 2 * e >= hi


def test_log_ratio_and_weakest_step(paper_rows):
    ds = world(paper_law, 0.01)
    d, s, n, _ = claims.log_ratio(ds, "normal_a0.20", "mono")
    assert n == 4 and d < 0 and s == pytest.approx(0.01 * math.sqrt(2) / 2)
    assert claims.log_ratio(ds, "mono", "mono")[0] == 0.0
    assert claims.log_ratio(ds, "mono", None)[2] == 0
    flipped = ds.copy(deep=True)
    flipped["N2"].loc[{"case": "mono", "phi": 0.5}] *= -1
    assert claims.log_ratio(flipped, "normal_a0.05", "mono", "N2")[1] == math.inf
    assert claims.weakest_step([1.0, 3.0, 3.5], [0.1, 0.1, 0.1]) == pytest.approx(
        (0.5, math.hypot(0.1, 0.1), math.inf))
    assert all(math.isnan(x) for x in claims.weakest_step([1.0], [0.1])[:2])


def test_adding_a_claim_is_adding_an_entry(tmp_path):
    """A claim computed from another table (here a CSV of predicted phi_m) joins the table."""
    ds = world(paper_law, 0.002)
    pd.DataFrame({"case": ["mono"], "phi_m_pred": [0.626]}).to_csv(tmp_path / "p.csv",
                                                                   index=False)

    def predicted_vs_fit(inp):
        pred = pd.read_csv(tmp_path / "p.csv").set_index("case").loc["mono", "phi_m_pred"]
        f = inp.fits.sel(case="mono")
        return claims.Estimate(float(f["phi_m"]) - pred, float(f["phi_m_err"]))

    extra = claims.Claim("predicted phi_m of mono", "= fitted", "off by 0.01 or more",
                         Criterion((0.0, 0.0), ((-math.inf, -0.01), (0.01, math.inf))),
                         predicted_vs_fit)
    rows = claims.claims_table(ds, fitting.fit_rheology(ds), extra=[extra])
    assert rows[-1]["claim"] == "predicted phi_m of mono"
    assert rows[-1]["our_value"] == pytest.approx(-0.002, abs=1e-4)
    assert rows[-1]["verdict"] == "contradicted"  # 0.002 off with an error of 2e-5
    assert len(rows) == 35


def test_files(paper_rows, tmp_path):
    rows = list(paper_rows.values())
    claims.write_claims(rows, tmp_path / "c.csv", tmp_path / "c.tex")
    with open(tmp_path / "c.csv") as fh:
        got = list(csv.DictReader(fh))
    assert tuple(got[0]) == claims.COLUMNS and len(got) == len(rows)
    assert {g["verdict"] for g in got} == {"reproduced"}
    tex = (tmp_path / "c.tex").read_text()
    assert tex.startswith(r"\begin{tabular}") and r"eta\_r" in tex and "Needed" in tex
    assert claims.counts(g["verdict"] for g in got) == {
        "reproduced": 34, "contradicted": 0, "inconclusive": 0, "not run": 0}


# -- the same on run files through aggregation and fitting ---------------------------------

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


def test_claims_on_run_files(rheo_fits):
    rheo, fits = rheo_fits
    by = {r["claim"]: r for r in claims.claims_table(rheo, fits)}
    zmin = by["zeta at the eta_r minimum, delta=4, phi=0.60"]
    # synthetic phi_m peaks at zeta = 0.65; grid 0.35, 0.5, 0.65, 0.85 -> vertex near 0.65
    assert zmin["our_value"] == pytest.approx(0.65, abs=0.06)
    red = by["eta_r reduction from mono at the zeta minimum, delta=4, phi=0.60"]
    eta_mono = (1 - 0.6 / 0.62) ** -2
    eta_min = (1 - 0.6 / synthetic_phi_m("bi_d4_z0.65")) ** -2
    assert red["our_value"] == pytest.approx(1 - eta_min / eta_mono, abs=3 * red["error"] + 1e-3)
    assert by["zeta at the eta_r minimum, delta=3, phi=0.60"]["verdict"] == "not run"
    # synthetic normal_a0.05 has phi_m 1 % above mono: eta_r 30 % lower at 0.6, many errors
    assert by["normal_a0.05 eta_r within error of mono"]["verdict"] == "contradicted"
    # synthetic phi_m: lognormal 0.3 -> 0.695 > normal 0.2 -> 0.66, so lower viscosity
    ln = by["lognormal_a0.30 below normal_a0.20 (similar a_max/a_min), phi=0.60"]
    assert ln["verdict"] == "reproduced" and ln["our_value"] > 5 * ln["error"]


def rheology_of_runs(tmp_path, cases_n, phis=(0.5, 0.6)):
    """The rheology dataset of one synthetic run per (case, N) and phi (same truth at any N)."""
    from polysusp.analysis.campaign import run_path
    from polysusp.analysis.synthetic import write_synthetic_run

    files = []
    for case, n in cases_n:
        for phi in phis:
            p = tmp_path / run_path(case, phi, 1, root="runs")
            write_synthetic_run(p, case, phi, 1, n_particles=n, strain=4.0, noise=0.03)
            files.append(str(p))
    return ag.build_rheology(files)


def test_finite_size_rows(tmp_path):
    rheo = rheology_of_runs(tmp_path, (("normal_a0.20", 30), ("normal_a0.20_N60", 60),
                                       ("mono", 30)))
    rows = {r["claim"]: r for r in claims.claims_table(rheo, fitting.fit_rheology(rheo))}
    row = rows["normal_a0.20_N60 vs normal_a0.20: eta_r difference at N=60"]
    # same synthetic truth at both N: the difference is noise only
    assert abs(row["our_value"]) < 4 * row["error"] and row["verdict"] != "contradicted"
    assert "2 phi compared" in row["criterion"]


def test_reduction_rows_caution_when_the_mono_reference_is_layered(rheo_fits):
    rheo, fits = rheo_fits
    name = "eta_r reduction from mono, normal_a0.20, phi=0.60"
    plain = {r["claim"]: r for r in claims.claims_table(rheo, fits)}[name]
    assert "layered" not in plain["criterion"]  # no layer_order (synthetic runs): no caution
    order = np.full((rheo.sizes["case"], rheo.sizes["phi"]), 4.0)
    layered = rheo.assign(layer_order=(("case", "phi"), order))
    by = {r["claim"]: r for r in claims.claims_table(layered, fits)}
    assert "layered" not in by[name]["criterion"]  # disordered: no caution
    layered["layer_order"].loc[{"case": "mono"}] = np.where(
        np.isclose(layered["phi"], 0.6), 15.0, 4.0)
    by = {r["claim"]: r for r in claims.claims_table(layered, fits)}
    for claim in (name, "eta_r reduction from mono at the zeta minimum, delta=4, phi=0.60"):
        assert "mono reference is layered (S_y = 15)" in by[claim]["criterion"]
    assert by[name]["our_value"] == plain["our_value"]  # value unchanged
    # disordered mean, one layered run left out of it: said so
    left_out = layered.assign(layer_order=(("case", "phi"), np.full(order.shape, 4.0)),
                              n_layered=(("case", "phi"), np.zeros(order.shape, int)))
    left_out["n_layered"].loc[{"case": "mono", "phi": 0.6}] = 1
    row = {r["claim"]: r for r in claims.claims_table(left_out, fits)}[name]
    assert "1 layered run of the mono reference left out of its mean" in row["criterion"]
    assert "is layered" not in row["criterion"]


def test_equivalents_are_paired_at_the_same_n(tmp_path):
    """A polydisperse case is compared with its equivalent at its own N: with the
    equivalent run only at N = 60, the base N = 30 case has no equivalence row, the N = 60
    repeat has, keyed by its name."""
    rheo = rheology_of_runs(tmp_path, (("normal_a0.20", 30), ("normal_a0.20_N60", 60),
                                       ("eqbi_normal_a0.20_N60", 60), ("mono", 30)))
    keys = {r["key"]: r for r in claims.claims_table(rheo, fitting.fit_rheology(rheo))}
    assert "equivalent_normal_a0.20_N60_eta_r" in keys
    assert not any(k.startswith("equivalent_normal_a0.20_") and "N60" not in k for k in keys)
    assert keys["equivalent_normal_a0.20_N60_eta_r"]["claim"].startswith(
        "normal_a0.20_N60 vs eqbi_normal_a0.20_N60")


def test_undecided_rows_say_which_tier_plans_them():
    assert claims.planned_in("zeta_min_d2", "inconclusive", {"decide tier": ["zeta_min_d2"]}
                             ) == "decide tier (target claim_zeta_min_d2)"
    assert claims.planned_in("zeta_min_d2", "not run", {"decide tier": ["phi_m_mono"]}
                             ) == claims.NOT_PLANNED
    assert claims.planned_in("zeta_min_d2", "reproduced", {"decide tier": ["zeta_min_d2"]}) == ""
    # a tier that decides the claim at another N plans it, under its own target
    at_400 = {"decide tier": ["equivalent_normal_a0.20_N400_eta_r"]}
    assert claims.planned_in("equivalent_normal_a0.20_eta_r", "inconclusive", at_400
                             ) == "decide tier (target claim_equivalent_normal_a0.20_N400_eta_r)"
    # the quantity N2 is not a particle number: its row is not the eta_r row
    assert claims.planned_in("equivalent_normal_a0.20_N2", "inconclusive", at_400
                             ) == claims.NOT_PLANNED
    assert claims.planned_in("equivalent_normal_a0.20_N2", "inconclusive",
                             {"d": ["equivalent_normal_a0.20_N400_N2"]}
                             ) == "d (target claim_equivalent_normal_a0.20_N400_N2)"
    assert claims.planned_in("equivalent_lognormal_a0.30_eta_r", "inconclusive", at_400
                             ) == claims.NOT_PLANNED
    # in the planning tier's own table the planned row is the claim: its repeat at another
    # N (a finite-size case) is not planned by it
    own = {"decide tier": ["predicted_phi_m_normal_a0.20"]}
    assert claims.planned_in("predicted_phi_m_normal_a0.20_N400", "not run", own,
                             ["predicted_phi_m_normal_a0.20", "predicted_phi_m_normal_a0.20_N400"]
                             ) == claims.NOT_PLANNED
    assert claims.planned_in("predicted_phi_m_normal_a0.20", "inconclusive", own,
                             ["predicted_phi_m_normal_a0.20"]
                             ) == "decide tier (target claim_predicted_phi_m_normal_a0.20)"
    rheo = synthetic.rheology(noise=0.0)
    rows = claims.claims_table(rheo, fitting.fit_rheology(rheo),
                               plans={"decide tier": ["phi_m_mono"]})
    for r in rows:
        if r["verdict"] in ("reproduced", "contradicted"):
            assert r["planned_in"] == ""
        else:
            assert r["planned_in"] in ("decide tier (target claim_phi_m_mono)",
                                       claims.NOT_PLANNED)
