"""polysusp.sim.structure: the layer structure factor against exact and statistical limits."""

import numpy as np
import pytest

from polysusp.sim.structure import LAYERED, layer_structure_factor


def test_perfect_layers_give_n_at_their_wavelength():
    length, spacing = 12.0, 2.0  # 6 layers, k = 2 pi 6 / 12 allowed
    y = np.repeat(np.arange(6) * spacing + 0.3, 40)
    s, lam = layer_structure_factor(y, length)
    assert s == pytest.approx(len(y), rel=1e-12) and lam == pytest.approx(spacing)


def test_translation_invariant_and_periodic():
    rng = np.random.default_rng(1)
    y = rng.uniform(0, 11.0, 300)
    a = layer_structure_factor(y, 11.0)
    b = layer_structure_factor((y + 3.7) % 11.0, 11.0)
    assert a[0] == pytest.approx(b[0], rel=1e-9) and a[1] == b[1]


def test_random_points_stay_far_below_the_layered_threshold():
    """Uniform points: S(k) is exponential with mean 1 for each k, so the maximum over the n_k
    allowed k has mean H(n_k) (harmonic number; +-10 % over 400 configurations) and exceeds
    LAYERED with probability <= n_k e^-LAYERED per configuration (~0.7 %: at most 3x that
    count allowed). LAYERED is applied to time averages, which stay near H(n_k)."""
    rng = np.random.default_rng(7)
    length = 11.2  # N = 200 mono box at phi = 0.6: wavelengths 2.24, 1.87, 1.6, 1.4 -> n = 5-8
    n_k = sum(1 for n in range(1, 10) if 1.3 < length / n < 2.3)
    vals = np.array([layer_structure_factor(rng.uniform(0, length, 200), length)[0]
                     for _ in range(400)])
    harmonic = sum(1.0 / i for i in range(1, n_k + 1))
    assert n_k == 4 and vals.mean() == pytest.approx(harmonic, rel=0.1)
    assert (vals > LAYERED).sum() <= 3 * 400 * n_k * np.exp(-LAYERED)
    assert vals.reshape(8, 50).mean(axis=1).max() < LAYERED / 2


def test_no_wavelength_in_range_gives_nan():
    s, lam = layer_structure_factor(np.array([0.1, 0.5]), 1.0)
    assert np.isnan(s) and np.isnan(lam)
