"""Bidisperse systems: moments, the statistically equivalent bidisperse system, radius sets.

A bidisperse system has small radius ``a_s`` and large radius ``a_l`` [<a>] with number
fraction ``rho`` of large particles and number-mean radius 1 (paper eqs. 1-3):

    rho a_l + (1 - rho) a_s = 1
    alpha^2 = (1 - rho)(a_s - 1)^2 + rho (a_l - 1)^2
    S alpha^3 = (1 - rho)(a_s - 1)^3 + rho (a_l - 1)^3

It is parameterised by the size ratio ``delta = a_l/a_s`` and the volume fraction of large
particles ``zeta = rho delta^3/(1 - rho + rho delta^3)`` (paper eq. 44). The three moment
equations have the closed-form solution used by :func:`equivalent_bidisperse`: the
two-point distribution has ``S = (1 - 2 rho)/sqrt(rho (1 - rho))``, so

    rho = (1 - S/sqrt(S^2 + 4))/2,  a_l = 1 + alpha sqrt((1-rho)/rho),  a_s = 1 - alpha sqrt(rho/(1-rho)).

Reference: Desmond & Weeks, Phys. Rev. E 90, 022204 (2014); Pednekar et al. (2018) Table 2.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import UserError


def _check_n(n) -> int:
    if isinstance(n, bool) or int(n) != n or int(n) < 2:
        raise UserError(f"number of particles must be an integer >= 2, got {n!r}")
    return int(n)


def equivalent_bidisperse(alpha: float, skewness: float) -> dict:
    """Equivalent bidisperse system of a distribution with mean 1, ``alpha`` and ``skewness``.

    Returns ``rho`` (number fraction of large particles), ``a_l``, ``a_s`` [<a>], ``delta``
    and ``zeta`` [-]. Raises :class:`UserError` when no bidisperse system with positive
    radii has these moments (alpha <= 0, or a_s <= 0).
    """
    alpha, skewness = float(alpha), float(skewness)
    if not (alpha > 0 and math.isfinite(alpha)):
        raise UserError(f"polydispersity alpha must be positive, got {alpha:g}")
    if not math.isfinite(skewness):
        raise UserError(f"skewness must be a finite number, got {skewness:g}")
    rho = 0.5 * (1.0 - skewness / math.sqrt(skewness * skewness + 4.0))
    a_l = 1.0 + alpha * math.sqrt((1.0 - rho) / rho)
    a_s = 1.0 - alpha * math.sqrt(rho / (1.0 - rho))
    if a_s <= 0:
        raise UserError(
            f"no bidisperse system with alpha={alpha:g} and skewness={skewness:g}: the small radius "
            f"would be {a_s:.3g} <= 0; lower alpha or raise the skewness"
        )
    delta = a_l / a_s
    return {"rho": rho, "a_l": a_l, "a_s": a_s, "delta": delta, "zeta": zeta_from_rho(rho, delta)}


def zeta_from_rho(rho: float, delta: float) -> float:
    """Volume fraction of large particles from their number fraction ``rho`` (paper eq. 44)."""
    d3 = delta**3
    return rho * d3 / (1.0 - rho + rho * d3)


def rho_from_zeta(zeta: float, delta: float) -> float:
    """Number fraction of large particles from their volume fraction ``zeta`` (inverse of eq. 44)."""
    return zeta / (zeta + delta**3 * (1.0 - zeta))


def _check_delta_zeta(delta, zeta, open_zeta: bool) -> tuple[float, float]:
    delta, zeta = float(delta), float(zeta)
    if not (delta >= 1.0 and math.isfinite(delta)):
        raise UserError(f"size ratio delta must be >= 1, got {delta:g}")
    ok = (0.0 < zeta < 1.0) if open_zeta else (0.0 <= zeta <= 1.0)
    if not ok:
        raise UserError(f"large-particle volume fraction zeta must be in {'(0, 1)' if open_zeta else '[0, 1]'}, got {zeta:g}")
    return delta, zeta


def bidisperse_moments(delta: float, zeta: float) -> dict:
    """Inverse direction: ``rho``, ``a_l``, ``a_s`` [<a>], ``alpha``, ``skewness`` of (delta, zeta).

    Requires delta > 1 and 0 < zeta < 1 (otherwise the system is monodisperse).
    """
    delta, zeta = _check_delta_zeta(delta, zeta, open_zeta=True)
    if delta == 1.0:
        raise UserError("size ratio delta must be > 1 for a bidisperse system")
    rho = rho_from_zeta(zeta, delta)
    a_s = 1.0 / (1.0 - rho + rho * delta)
    a_l = delta * a_s
    q = math.sqrt(rho * (1.0 - rho))
    return {"rho": rho, "a_l": a_l, "a_s": a_s, "alpha": q * (a_l - a_s), "skewness": (1.0 - 2.0 * rho) / q}


def bidisperse_radii(delta: float, zeta: float, n: int):
    """Radii of ``n`` particles of a bidisperse system with mean radius exactly 1.

    The number of large particles ``n_l`` is the integer whose volume fraction is closest to
    ``zeta`` (1 <= n_l <= n - 1 for 0 < zeta < 1; zeta = 0 or 1, or delta = 1, give n
    particles of radius 1). Small radii come first. Returns ``(radii, realised_zeta)``.
    """
    delta, zeta = _check_delta_zeta(delta, zeta, open_zeta=False)
    n = _check_n(n)
    if delta == 1.0 or zeta in (0.0, 1.0):
        return np.ones(n), zeta
    n_l = np.arange(1, n)
    rho = n_l / n
    z = rho * delta**3 / (1.0 - rho + rho * delta**3)
    k = int(np.argmin(np.abs(z - zeta)))
    nl, rho_k = int(n_l[k]), float(rho[k])
    a_s = 1.0 / (1.0 - rho_k + rho_k * delta)
    radii = np.concatenate([np.full(n - nl, a_s), np.full(nl, delta * a_s)])
    return radii, float(z[k])
