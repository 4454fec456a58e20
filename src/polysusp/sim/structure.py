"""Shear-induced layering: the layer structure factor along the velocity gradient.

S_y = max over k of |sum_i exp(i k y_i)|^2 / N, with k = 2 pi n / L_y the box's wave numbers
whose wavelength is 1.3-2.3 a_ref (one layer per particle diameter or a little less). Randomly
placed points give S_y ~ 2 (S(k) is exponential with mean 1 for each of the few allowed k); a
dense disordered suspension fluctuates around 2-3 (normal alpha = 0.05, N = 200, phi = 0.6:
time average 2.7 over strain 1-4); a suspension stacked in sliding layers normal to the
gradient gives S_y of the order of the number of particles per layer (the monodisperse run of
the same tier: 14 at strain 1.5-2, 8-12 afterwards, time average 9.0, while its eta_r fell from
~1000 to ~200). The run driver stores S_y at every sample (series ``layer_order``); the
aggregation averages it after the transient, and the figures and the claims table call a point
layered above LAYERED.
"""

from __future__ import annotations

import numpy as np

#: time-averaged S_y above which the figures and the claims table call a run layered
#: (about twice the disordered value; the layered monodisperse example is at 9)
LAYERED = 6.0


def layer_structure_factor(coord, length: float, wavelengths=(1.3, 2.3)) -> tuple[float, float]:
    """(largest S(k), its wavelength [a_ref]) of one coordinate over k = 2 pi n / length;
    (nan, nan) if no wave number of the box falls in ``wavelengths``."""
    coord = np.asarray(coord, dtype=np.float64)
    n = np.arange(1, int(length / wavelengths[0]) + 2)
    lam = length / n
    n = n[(lam > wavelengths[0]) & (lam < wavelengths[1])]
    if n.size == 0 or coord.size == 0:
        return float("nan"), float("nan")
    phase = np.outer(2.0 * np.pi * n / length, coord)
    s = (np.cos(phase).sum(axis=1) ** 2 + np.sin(phase).sum(axis=1) ** 2) / coord.size
    return float(s.max()), float(length / n[s.argmax()])
