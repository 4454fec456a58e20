"""Tests of the shared figure style: deterministic bytes, labels."""

import hashlib

import numpy as np
import pytest

from polysusp.figures import style


def _make(tmp_path, tag):
    fig, ax = style.figure()
    x = np.linspace(0, 1, 50)
    ax.plot(x, x**2, label=style.label("phi"))
    ax.set_xlabel(style.label("phi"))
    ax.set_ylabel(style.label("eta_r"))
    ax.legend()
    style.panel_label(ax, "a)")
    pdf, png = tmp_path / f"{tag}.pdf", tmp_path / f"{tag}.png"
    style.save_figure(fig, pdf, png)
    return [hashlib.sha256(p.read_bytes()).hexdigest() for p in (pdf, png)]


def test_save_figure_is_deterministic(tmp_path):
    assert _make(tmp_path, "one") == _make(tmp_path, "two")


def test_pdf_has_no_creation_date(tmp_path):
    _make(tmp_path, "x")
    assert b"CreationDate" not in (tmp_path / "x.pdf").read_bytes()


def test_labels():
    assert style.label("eta_r") == r"$\eta_r$"
    assert style.label("zeta") == r"$\zeta$"
    with pytest.raises(ValueError, match="no axis label"):
        style.label("nonsense")
