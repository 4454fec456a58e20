"""Verdict logic on intervals (polysusp.analysis.verdict)."""

import math

import pytest

from polysusp.analysis.verdict import INF, VERDICTS, Criterion

ZETA = Criterion((0.65, 0.70), ((-INF, 0.5), (1.0, INF)), tol=0.05)
REDUCTION = Criterion((0.50, 0.50), ((-INF, 0.0),), tol=0.10)
ORDER = Criterion((0.0, INF), ((-INF, 0.0),), size=0.25)
EQUAL = Criterion((0.0, 0.0), ((-INF, -0.1), (0.1, INF)))


@pytest.mark.parametrize("test, value, error, want", [
    (ZETA, 0.66, 0.02, "reproduced"),        # [0.62, 0.70] meets [0.60, 0.75], above 0.5
    (ZETA, 0.66, 0.09, "inconclusive"),      # [0.48, 0.84] reaches the null zeta <= 0.5
    (ZETA, 0.32, 0.17, "inconclusive"),      # the smoke-tier value: [-0.02, 0.66]
    (ZETA, 0.40, 0.05, "contradicted"),      # [0.30, 0.50] misses [0.60, 0.75]
    (ZETA, 0.95, 0.02, "contradicted"),
    (ZETA, 0.55, 0.025, "inconclusive"),     # [0.50, 0.60]: closed ranges, touches 0.5
    (ZETA, 0.56, 0.025, "reproduced"),       # [0.51, 0.61]
    (REDUCTION, 0.45, 0.05, "reproduced"),
    (REDUCTION, -1.04, 1.1, "inconclusive"),  # the smoke-tier value
    (REDUCTION, 0.10, 0.05, "contradicted"),  # [0.0, 0.2] misses [0.4, 0.6]
    (REDUCTION, 0.30, 0.2, "inconclusive"),   # meets the paper and 0
    (ORDER, 1.25, 1.0, "inconclusive"),       # a step of 1.25 combined errors is not 2
    (ORDER, 0.3, 0.1, "reproduced"),
    (ORDER, -0.3, 0.1, "contradicted"),
    (EQUAL, 0.01, 0.02, "reproduced"),        # [-0.03, 0.05] inside (-0.1, 0.1), holds 0
    (EQUAL, 0.03, 0.05, "inconclusive"),      # holds 0 but reaches 0.1
    (EQUAL, 0.2, 0.05, "contradicted"),       # excludes 0
    (EQUAL, 0.0, math.nan, "inconclusive"),   # no error: cannot tell
    (EQUAL, math.nan, 0.1, "not run"),
])
def test_verdicts(test, value, error, want):
    got = test.verdict(value, error)
    assert got == want and got in VERDICTS


def test_edges_are_closed():
    # an interval touching the widened paper range is consistent with it
    assert REDUCTION.verdict(0.2, 0.1) == "inconclusive"   # [0.0, 0.4]: meets 0.4 and 0
    assert REDUCTION.verdict(0.2 - 1e-9, 0.1) == "contradicted"
    assert REDUCTION.verdict(0.25, 0.1) == "reproduced"    # [0.05, 0.45]


def test_tolerance_is_used_never_more():
    t = Criterion((0.624, 0.624), ((0.64, INF),), tol=0.01)
    assert t.verdict(0.6285, 0.001) == "reproduced"          # the default tier's mono phi_m
    assert t.verdict(0.6365, 0.001) == "contradicted"        # [0.6345, 0.6385] misses 0.634
    assert t.verdict(0.633, 0.004) == "inconclusive"         # [0.625, 0.641] reaches 0.64


def test_needed_error():
    assert ZETA.needed_error() == pytest.approx(0.075)       # (0.65 - 0.5) / 2
    assert REDUCTION.needed_error() == pytest.approx(0.25)
    assert EQUAL.needed_error() == pytest.approx(0.05)
    assert ORDER.needed_error() == pytest.approx(0.125)      # from the paper's size
    bare = Criterion((0.0, INF), ((-INF, 0.0),))
    assert bare.needed_error(0.3) == pytest.approx(0.15)     # from our value
    assert math.isnan(bare.needed_error(-0.3)) and math.isnan(bare.needed_error())
    # at the needed error, an interval centred on the paper value just misses the null
    e = ZETA.needed_error()
    assert ZETA.verdict(0.65, 0.999 * e) == "reproduced"
    assert ZETA.verdict(0.65, 1.001 * e) == "inconclusive"


@pytest.mark.parametrize("test, value, want", [
    (ZETA, 0.545, "contradicted"),   # the decide tier's delta 2 vertex: 0.055 below 0.60
    (ZETA, 0.66, "reproduced"),      # inside the paper range: 0.16 above the null
    (REDUCTION, 0.30, "reproduced"),  # 0.30 from the null, 0.10 from the widened 0.40
    (EQUAL, -0.03, "reproduced"),   # 0.07 from the null, 0.03 from 0
    (EQUAL, 0.3, "contradicted"),    # in the null: only a contradiction can decide it
])
def test_decision_error_is_where_our_value_is_just_decided(test, value, want):
    e = test.decision_error(value)
    assert test.verdict(value, 0.999 * e) == want
    assert test.verdict(value, 1.001 * e) == "inconclusive"


def test_decision_error_without_a_value_or_a_gap_is_nan():
    assert math.isnan(ZETA.decision_error(math.nan))
    touching = Criterion((0.0, INF), ((-INF, 0.0),))
    assert math.isnan(touching.decision_error(0.0))
    # centred on the paper's value it is the needed error
    assert ZETA.decision_error(0.675) == pytest.approx((0.675 - 0.5) / 2)
    assert EQUAL.decision_error(0.0) == pytest.approx(EQUAL.needed_error())


def test_bad_tests_refused():
    with pytest.raises(ValueError):
        Criterion((0.7, 0.6), ())
    with pytest.raises(ValueError):
        Criterion((0.6, 0.7), ((1.0, 0.0),))
    with pytest.raises(ValueError):
        Criterion((0.6, 0.7), (), tol=-0.1)


def test_describe_names_the_ranges():
    text = ZETA.describe()
    assert "[0.65, 0.7] +- 0.05" in text and "[-oo, 0.5] or [1, oo]" in text
