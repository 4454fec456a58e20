"""Table 1 distributions: moments by numerical integration against the closed forms."""

import math

import numpy as np
import pytest
from scipy import integrate

from polysusp.errors import UserError
from polysusp.psd import distribution


@pytest.mark.parametrize("family", ["normal", "lognormal"])
@pytest.mark.parametrize("alpha", [0.05, 0.2, 0.3])
def test_moments_by_quadrature(family, alpha):
    d = distribution(family, alpha)
    lo, hi = (1e-9 if family == "lognormal" else 1 - 20 * alpha), 1 + 20 * alpha
    mass = integrate.quad(d.pdf, lo, hi, limit=200)[0]
    mean = integrate.quad(lambda a: a * d.pdf(a), lo, hi, limit=200)[0]
    var = integrate.quad(lambda a: (a - 1) ** 2 * d.pdf(a), lo, hi, limit=200)[0]
    m3 = integrate.quad(lambda a: (a - 1) ** 3 * d.pdf(a), lo, hi, limit=200)[0]
    assert mass == pytest.approx(1.0, abs=1e-9)
    assert mean == pytest.approx(1.0, abs=1e-9) and d.mean == pytest.approx(1.0, abs=1e-14)
    assert math.sqrt(var) == pytest.approx(alpha, rel=1e-8) and d.std == pytest.approx(alpha)
    assert m3 / var**1.5 == pytest.approx(d.skewness, abs=1e-6)


def test_lognormal_skewness_formula():
    # Table 1: S = (e^{s^2}+2) sqrt(e^{s^2}-1) with e^{s^2} = 1 + alpha^2 -> S = (3 + a^2) a
    for alpha in (0.05, 0.1, 0.3):
        assert distribution("lognormal", alpha).skewness == pytest.approx((3 + alpha**2) * alpha)


@pytest.mark.parametrize("family", ["normal", "lognormal"])
def test_ppf_inverts_cdf(family):
    d = distribution(family, 0.2)
    u = np.linspace(0.001, 0.999, 101)
    assert np.allclose(d.cdf(d.ppf(u)), u, atol=1e-12)


@pytest.mark.parametrize("family,alpha", [("gamma", 0.1), ("normal", 0.0), ("normal", -1), ("lognormal", "x")])
def test_bad_input(family, alpha):
    with pytest.raises(UserError):
        distribution(family, alpha)
