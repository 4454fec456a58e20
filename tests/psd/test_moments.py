"""Moments of radius samples: known values and invariances (property tests)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from polysusp.errors import UserError
from polysusp.psd import moments

radii = arrays(np.float64, st.integers(3, 60),
               elements=st.floats(0.2, 3.0, allow_nan=False, allow_infinity=False))


def test_two_point_values():
    # 3 particles of 0.5 and 1 of 2.5: mean 1, var 0.75, third moment 0.75
    m = moments([0.5, 0.5, 0.5, 2.5])
    assert m["mean"] == pytest.approx(1.0)
    assert m["alpha"] == pytest.approx(np.sqrt(0.75))
    assert m["skewness"] == pytest.approx(0.75 / 0.75**1.5)


def test_symmetric_sample_has_zero_skewness():
    m = moments([0.8, 0.9, 1.0, 1.1, 1.2])
    assert m["mean"] == pytest.approx(1.0)
    assert m["skewness"] == pytest.approx(0.0, abs=1e-12)


def test_monodisperse():
    m = moments(np.full(10, 1.3))
    assert m["alpha"] == 0.0 and np.isnan(m["skewness"])


@settings(max_examples=60, deadline=None)
@given(radii, st.floats(0.1, 10.0))
def test_scaling_invariance(a, c):
    if np.ptp(a) < 1e-3:
        return
    m, mc = moments(a), moments(c * a)
    assert mc["mean"] == pytest.approx(c * m["mean"], rel=1e-10)
    assert mc["alpha"] == pytest.approx(m["alpha"], rel=1e-8)
    assert mc["skewness"] == pytest.approx(m["skewness"], rel=1e-6, abs=1e-8)


@settings(max_examples=60, deadline=None)
@given(radii, st.floats(0.0, 5.0))
def test_shift_keeps_std_and_skewness(a, s):
    if np.ptp(a) < 1e-3:
        return
    m, ms = moments(a), moments(a + s)
    assert ms["mean"] == pytest.approx(m["mean"] + s, rel=1e-10)
    assert ms["alpha"] * ms["mean"] == pytest.approx(m["alpha"] * m["mean"], rel=1e-7)
    assert ms["skewness"] == pytest.approx(m["skewness"], rel=1e-6, abs=1e-7)


@settings(max_examples=40, deadline=None)
@given(radii)
def test_mirror_flips_skewness(a):
    if np.ptp(a) < 1e-3:
        return
    assert moments(4.0 - a)["skewness"] == pytest.approx(-moments(a)["skewness"], rel=1e-6, abs=1e-7)


@pytest.mark.parametrize("bad", [[1.0], [], [1.0, -1.0], [1.0, np.nan]])
def test_bad_input(bad):
    with pytest.raises(UserError):
        moments(bad)
