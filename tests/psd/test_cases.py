"""Case names (docs/design.md)."""

import pytest

from polysusp.errors import UserError
from polysusp.psd import case_name, parse_case


@pytest.mark.parametrize("name,expect", [
    ("normal_a0.20", {"family": "normal", "alpha": 0.2, "n": 1000, "equivalent": False}),
    ("lognormal_a0.30_N2000", {"family": "lognormal", "alpha": 0.3, "n": 2000, "equivalent": False}),
    ("eqbi_normal_a0.05", {"family": "normal", "alpha": 0.05, "n": 1000, "equivalent": True}),
])
def test_round_trip(name, expect):
    p = parse_case(name)
    assert p == expect
    n = None if p["n"] == 1000 else p["n"]
    assert case_name(p["family"], p["alpha"], n, p["equivalent"]) == name


@pytest.mark.parametrize("bad", ["normal_a0.2", "bi_d2_z0.65", "gamma_a0.20", "normal_a0.20_N"])
def test_bad(bad):
    with pytest.raises(UserError):
        parse_case(bad)
