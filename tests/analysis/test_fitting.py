"""Maron-Pierce fits recover a known phi_m within their stated errors."""

import numpy as np
import pytest

from polysusp.analysis import fitting
from polysusp.analysis.fitting import fit_amplitude_form, fit_maron_pierce, maron_pierce

PHI = np.array([0.40, 0.45, 0.50, 0.54, 0.56, 0.58, 0.60])


def test_exact_data_give_exact_phi_m():
    f = fit_maron_pierce(PHI, maron_pierce(PHI, 0.64), 0.01 * maron_pierce(PHI, 0.64))
    assert f.phi_m == pytest.approx(0.64, abs=1e-7)
    assert f.chi2_red == pytest.approx(0.0, abs=1e-8)
    assert f.n_points == 7


@pytest.mark.parametrize("phi_m, rel", [(0.625, 0.03), (0.68, 0.10)])
def test_coverage_of_phi_m_error(phi_m, rel):
    """Over 300 noisy realisations ~68 % (95 %) of the fits lie within 1 (2) stated errors,
    and chi2_red averages ~1."""
    rng = np.random.default_rng(1)
    z, chi = [], []
    for _ in range(300):
        eta = maron_pierce(PHI, phi_m)
        err = rel * eta
        f = fit_maron_pierce(PHI, eta + err * rng.standard_normal(PHI.size), err)
        z.append((f.phi_m - phi_m) / f.phi_m_err)
        chi.append(f.chi2_red)
    z = np.abs(z)
    assert 0.60 < np.mean(z < 1) < 0.76
    assert 0.91 < np.mean(z < 2) < 0.99
    assert np.mean(chi) == pytest.approx(1.0, abs=0.15)


def test_amplitude_form_for_normal_stresses():
    rng = np.random.default_rng(2)
    hits = 0
    for _ in range(200):
        y = -0.3 * maron_pierce(PHI, 0.65)  # N2 < 0: the sign is folded away
        err = 0.05 * np.abs(y)
        g = fit_amplitude_form(PHI, y + err * rng.standard_normal(PHI.size), err)
        hits += abs(g.phi_m - 0.65) < g.phi_m_err
    assert g.amp == pytest.approx(0.3, rel=0.2)
    assert 0.58 < hits / 200 < 0.78


def test_too_few_points_give_nan_and_nan_points_are_dropped():
    f = fit_maron_pierce(PHI[:2], maron_pierce(PHI[:2], 0.64), [0.1, 0.1])
    assert np.isnan(f.phi_m) and f.n_points == 2
    eta = maron_pierce(PHI, 0.64)
    eta[2] = np.nan
    f = fit_maron_pierce(PHI, eta, 0.01 * np.nan_to_num(eta, nan=1.0))
    assert f.n_points == 6 and f.phi_m == pytest.approx(0.64, abs=1e-6)


def test_phi_m_dof_combines_the_points():
    """Welch-Satterthwaite over the points' shares: between the smallest and the sum of the
    points' degrees of freedom, 0 if one point has none."""
    phi = np.array([0.5, 0.55, 0.58, 0.6])
    err = np.array([0.2, 0.6, 2.0, 6.0])
    d = fitting.phi_m_dof(phi, err, [2.0, 2.0, 2.0, 2.0], 0.63)
    assert 2.0 <= d <= 8.0
    assert fitting.phi_m_dof(phi, err, [2.0, 2.0, 2.0, 0.0], 0.63) == 0.0
    assert fitting.phi_m_dof(phi, err, [np.inf] * 4, 0.63) == np.inf


def test_fit_points_leave_out_undecidable_points_while_enough_remain():
    mask = np.array([True, True, True, True, False])
    eta = np.array([5.0, 9.0, 20.0, 40.0, 80.0])
    assert fitting.fit_points(mask, eta, [3, 0, 2, 2, 2]).tolist() == [True, False, True,
                                                                       True, False]
    # two decidable points are too few: every point enters (and the fit has 0 dof)
    assert fitting.fit_points(mask, eta, [3, 0, 0, 2, 2]).tolist() == [True] * 4 + [False]
    assert fitting.fit_points(mask, eta, None).tolist() == [True] * 4 + [False]


def test_a_wrong_point_without_dof_does_not_enter_the_fit():
    """Synthetic truth: a case's point with dof 0 carries a value 30 % off; the fit over the
    other four recovers the true phi_m and has degrees of freedom, and with the point
    decidable the fit is pulled away by it."""
    from polysusp.analysis import synthetic

    rheo = synthetic.rheology(cases=["mono"], phis=(0.45, 0.5, 0.54, 0.58, 0.6), noise=0.0)
    true = synthetic.synthetic_phi_m("mono")
    eta = rheo["eta_r"].values.copy()
    eta[0, 1] *= 1.3
    rheo["eta_r"] = (("case", "phi"), eta)
    rheo["eta_r_err"] = (("case", "phi"), 0.01 * eta)
    dof = np.full(eta.shape, 2.0)
    dof[0, 1] = 0.0
    rheo["eta_r_dof"] = (("case", "phi"), dof)
    fits = fitting.fit_rheology(rheo)
    assert int(fits["n_points"].values[0]) == 4
    assert fits["phi_m"].values[0] == pytest.approx(true, abs=1e-6)
    assert fits["phi_m_dof"].values[0] >= 2.0
    rheo["eta_r_dof"] = (("case", "phi"), np.full(eta.shape, 2.0))
    pulled = fitting.fit_rheology(rheo)
    assert int(pulled["n_points"].values[0]) == 5
    assert abs(pulled["phi_m"].values[0] - true) > 1e-4  # dense points dominate the fit
