"""Equivalent bidisperse systems: moment equations, round trips, radius sets."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from polysusp.errors import UserError
from polysusp.psd import bidisperse_moments, bidisperse_radii, equivalent_bidisperse, moments


@settings(max_examples=100, deadline=None)
@given(st.floats(0.01, 0.45), st.floats(-1.0, 3.0))
def test_solution_satisfies_paper_equations(alpha, s):
    eq = equivalent_bidisperse(alpha, s)
    rho, al, as_ = eq["rho"], eq["a_l"], eq["a_s"]
    assert rho * al + (1 - rho) * as_ == pytest.approx(1.0, abs=1e-12)                     # eq 3
    assert np.sqrt((1 - rho) * (as_ - 1) ** 2 + rho * (al - 1) ** 2) == pytest.approx(alpha)  # eq 1
    s_back = ((1 - rho) * (as_ - 1) ** 3 + rho * (al - 1) ** 3) / alpha**3                  # eq 2
    assert s_back == pytest.approx(s, abs=1e-9)
    assert eq["delta"] == pytest.approx(al / as_)
    assert eq["zeta"] == pytest.approx(rho * eq["delta"] ** 3 / (1 - rho + rho * eq["delta"] ** 3))


@settings(max_examples=100, deadline=None)
@given(st.floats(0.01, 0.45), st.floats(-1.0, 3.0))
def test_round_trip_alpha_s(alpha, s):
    eq = equivalent_bidisperse(alpha, s)
    back = bidisperse_moments(eq["delta"], eq["zeta"])
    assert back["alpha"] == pytest.approx(alpha, rel=1e-9)
    assert back["skewness"] == pytest.approx(s, abs=1e-8)
    for k in ("rho", "a_l", "a_s"):
        assert back[k] == pytest.approx(eq[k], rel=1e-9)


@settings(max_examples=100, deadline=None)
@given(st.floats(1.05, 4.0), st.floats(0.02, 0.98))
def test_round_trip_delta_zeta(delta, zeta):
    m = bidisperse_moments(delta, zeta)
    eq = equivalent_bidisperse(m["alpha"], m["skewness"])
    assert eq["delta"] == pytest.approx(delta, rel=1e-8)
    assert eq["zeta"] == pytest.approx(zeta, rel=1e-8)


def test_symmetric_case():
    eq = equivalent_bidisperse(0.2, 0.0)
    assert eq["rho"] == 0.5 and eq["a_l"] == pytest.approx(1.2) and eq["a_s"] == pytest.approx(0.8)


@pytest.mark.parametrize("delta,zeta,n", [(2, 0.65, 1000), (3, 0.15, 1000), (4, 0.5, 2000), (1.5, 0.77, 97)])
def test_radius_sets(delta, zeta, n):
    r, z = bidisperse_radii(delta, zeta, n)
    assert r.shape == (n,)
    assert r.mean() == pytest.approx(1.0, abs=1e-12)
    assert r.max() / r.min() == pytest.approx(delta)
    n_l = int(np.sum(r > r.min()))
    rho = n_l / n
    assert z == pytest.approx(rho * delta**3 / (1 - rho + rho * delta**3))
    # no other integer count is closer to the target zeta
    for m in (n_l - 1, n_l + 1):
        rr = m / n
        assert abs(rr * delta**3 / (1 - rr + rr * delta**3) - zeta) >= abs(z - zeta) - 1e-15
    mom = moments(r)
    target = bidisperse_moments(delta, z)
    assert mom["alpha"] == pytest.approx(target["alpha"], rel=1e-9)


def test_radius_set_limits():
    r, z = bidisperse_radii(2.0, 0.0, 10)
    assert np.all(r == 1.0) and z == 0.0
    r, z = bidisperse_radii(2.0, 0.001, 10)   # stays bidisperse: at least one large particle
    assert np.sum(r > r.min()) == 1


@pytest.mark.parametrize("args", [(0.5, 0.5, 10), (2, 1.5, 10), (2, 0.5, 1), (2, 0.5, 2.5)])
def test_radius_set_bad_input(args):
    with pytest.raises(UserError):
        bidisperse_radii(*args)


@pytest.mark.parametrize("args", [(0.0, 0.0), (-0.1, 0.3), (0.9, -3.0)])
def test_equivalent_bad_input(args):
    with pytest.raises(UserError):
        equivalent_bidisperse(*args)
