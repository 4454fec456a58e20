"""Table 2 against the values printed in the paper (Pednekar, Chun & Morris 2018)."""

import pytest

from polysusp.psd.tables import table2_rows

# alpha: (S, delta, zeta) for normal, (S, delta, zeta) for log-normal, as printed
# (normal 0.25 and 0.30 are printed with the footnote "simulations not run")
PAPER_TABLE2 = {
    0.05: ((0.0, 1.11, 0.58), (0.15, 1.11, 0.54)),
    0.10: ((0.0, 1.22, 0.65), (0.30, 1.22, 0.57)),
    0.15: ((0.0, 1.35, 0.71), (0.45, 1.35, 0.61)),
    0.20: ((0.0, 1.50, 0.77), (0.61, 1.50, 0.65)),
    0.25: ((0.0, 1.67, 0.82), (0.77, 1.65, 0.68)),
    0.30: ((0.0, 1.86, 0.87), (0.93, 1.82, 0.71)),
}


@pytest.mark.parametrize("alpha", sorted(PAPER_TABLE2))
@pytest.mark.parametrize("family", ["normal", "lognormal"])
def test_analytic_values_match_paper(family, alpha):
    (row,) = table2_rows([alpha], families=[family])
    s, delta, zeta = PAPER_TABLE2[alpha][0 if family == "normal" else 1]
    assert row["S"] == pytest.approx(s, abs=0.01)
    assert row["delta"] == pytest.approx(delta, abs=0.01)
    assert row["zeta"] == pytest.approx(zeta, abs=0.01)


def test_sampled_columns():
    attrs = {"alpha": 0.199, "skewness": 0.02, "n_particles": 1000}
    rows = table2_rows([0.2, 0.25], {("normal", 0.2): attrs}, families=["normal"])
    assert rows[0]["sampled"] and rows[0]["alpha_sampled"] == 0.199
    assert rows[0]["delta_sampled"] == pytest.approx(1.5, abs=0.01)
    assert not rows[1]["sampled"]
