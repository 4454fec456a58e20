"""Equivalent bidisperse radius sets of polydisperse cases."""

import pytest

from polysusp.errors import UserError
from polysusp.psd import equivalent_bidisperse, equivalent_case, sample_psd


def test_analytic_equivalent_of_lognormal():
    ds = equivalent_case("lognormal", 0.2, 1000)
    a = ds.attrs
    eq = equivalent_bidisperse(0.2, (3 + 0.04) * 0.2)
    assert a["case"] == "eqbi_lognormal_a0.20" and a["family"] == "eqbi_lognormal"
    assert a["delta"] == pytest.approx(eq["delta"]) and a["zeta_target"] == pytest.approx(eq["zeta"])
    r = ds.radius.values
    assert r.mean() == pytest.approx(1.0, abs=1e-12)
    assert r.max() / r.min() == pytest.approx(eq["delta"])
    assert a["n_large"] + a["n_small"] == 1000 and abs(a["zeta"] - eq["zeta"]) < 1e-3


def test_from_sample():
    psd = sample_psd("normal", 0.2, n=500, candidates=20, seed=1)
    ds = equivalent_case("normal", 0.2, 500, source="sample", psd=psd)
    assert ds.attrs["alpha_target"] == psd.attrs["alpha"]
    assert ds.attrs["case"] == "eqbi_normal_a0.20_N500" and ds.sizes["particle"] == 500
    assert ds.attrs["source_case"] == "normal_a0.20_N500"


def test_bad_source():
    with pytest.raises(UserError):
        equivalent_case("normal", 0.2, 100, source="guess")
    with pytest.raises(UserError):
        equivalent_case("normal", 0.2, 100, source="sample")
