"""The two size-distribution figures: prepared data checked, plots deterministic."""

import hashlib

import numpy as np
import pytest
from scipy import integrate

from polysusp.figures import psd_hist, psd_pdf
from polysusp.psd import equivalent_case, sample_psd


def test_pdf_prepare_normalised():
    p = psd_pdf.prepare({"normal": [0.2, 0.05], "lognormal": [0.3]}, a_min=0.0, a_max=3.0, n_points=3001)
    assert [al for al, _ in p["curves"]["normal"]] == [0.05, 0.2]
    for family in ("normal", "lognormal"):
        for _, pdf in p["curves"][family]:
            assert integrate.trapezoid(pdf, p["a"]) == pytest.approx(1.0, abs=1e-4)


@pytest.fixture(scope="module")
def hist_prepared():
    psd = {f: sample_psd(f, 0.2, n=400, candidates=20, seed=1) for f in ("normal", "lognormal")}
    eq = {f: equivalent_case(f, 0.2, 400) for f in ("normal", "lognormal")}
    return psd, eq, psd_hist.prepare(psd, eq)


def test_hist_prepare(hist_prepared):
    psd, eq, p = hist_prepared
    for family in ("normal", "lognormal"):
        q = p[family]
        assert np.sum(q["density"] * np.diff(q["edges"])) == pytest.approx(1.0)
        assert np.allclose(q["density"], psd[family]["hist_density"].values)
        assert q["fractions"].sum() == pytest.approx(1.0)
        assert q["delta"] == pytest.approx(eq[family].attrs["delta"])
    assert p["normal"]["fractions"] == pytest.approx([0.5, 0.5])


def test_plots_are_deterministic(tmp_path, hist_prepared):
    *_, p = hist_prepared
    digests = []
    for tag in ("one", "two"):
        pdf, png = tmp_path / f"h{tag}.pdf", tmp_path / f"h{tag}.png"
        psd_hist.plot(p, pdf, png)
        q = tmp_path / f"p{tag}.pdf"
        psd_pdf.plot(psd_pdf.prepare({"normal": [0.1], "lognormal": [0.2]}), q, None)
        digests.append([hashlib.sha256(f.read_bytes()).hexdigest() for f in (pdf, png, q)])
    assert digests[0] == digests[1]
