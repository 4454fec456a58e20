"""A small synthetic campaign of run files (session-wide, written once)."""

import pytest

from polysusp.analysis.campaign import run_path
from polysusp.analysis.synthetic import write_synthetic_run

BI = [f"bi_d{d}_z{z:.2f}" for d in (2, 4) for z in (0.35, 0.5, 0.65, 0.85)]
POLY = ["normal_a0.05", "normal_a0.20", "eqbi_normal_a0.20", "lognormal_a0.30",
        "eqbi_lognormal_a0.30"]
PHIS = [0.40, 0.50, 0.56, 0.60]


@pytest.fixture(scope="session")
def synthetic_campaign(tmp_path_factory):
    """{(case, phi, seed): (path, truth)}; bidisperse only at phi 0.6 except z=0.65."""
    root = tmp_path_factory.mktemp("runs")
    out = {}
    for case in ["mono", *BI, *POLY]:
        phis = PHIS if (not case.startswith("bi") or case.endswith("0.65")) else [0.60]
        for phi in phis:
            for seed in (1, 2, 3):
                p = root / run_path(case, phi, seed, root="runs")
                truth = write_synthetic_run(p, case, phi, seed, n_particles=24, strain=6.0,
                                            transient=1.0, noise=0.05)
                out[(case, phi, seed)] = (str(p), truth)
    return out
