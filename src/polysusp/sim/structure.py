"""Shear-induced layering: the layer structure factor along the velocity gradient.

S_y = max over k of |sum_i exp(i k y_i)|^2 / N, with k = 2 pi n / L_y the box's wave numbers
whose wavelength is 1.3-2.3 a_ref (one layer per particle diameter or a little less). A dense
disordered suspension gives S_y ~ 4 (its structure factor is ~3 near this wavelength, and the
maximum over the few allowed k is larger; median 4.1 over the default-tier snapshots); a
suspension stacked in sliding layers normal to the gradient gives S_y of the order of the
number of particles per layer (the monodisperse N = 200 run at phi = 0.6: 11-20). The run
driver stores it at every sample (series ``layer_order``), so that a time average can tell a
layered run, whose viscosity drops, from a disordered one.
"""

from __future__ import annotations

import numpy as np

#: time-averaged S_y above which the aggregation and the figures call a run layered
LAYERED = 8.0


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
