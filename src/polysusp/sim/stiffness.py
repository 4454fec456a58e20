"""Contact stiffness for production runs (docs/model.md §4.8).

The model stands for nearly rigid particles: results must not depend on kn. Overlaps scale
as delta/abar ~ f/(kn abar^2) with contact forces f ~ sigma abar^2, so at fixed target
overlap kn grows with the stress. Two tools:

* :func:`initial_stiffness` - a starting kn [6 pi eta0 a_ref gammadot] from a Maron-Pierce
  estimate of the viscosity at phi (calibrated on the LF_DEM reference: kn = 2000 gives
  max overlaps of ~8 % at eta_r ~ 47).
* :class:`StiffnessTuner` - during the transient only, raises kn (kt = kn/2) whenever the
  running mean of the sampled maximum overlap exceeds ``target`` (default
  :data:`OVERLAP_TARGET` of the pair's mean radius); never lowers it, never changes it after
  the transient, so the averaged part of the run has one fixed kn (recorded in the run file).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

#: default max-overlap target delta/abar of kn tuning (docs/model.md §4.8)
OVERLAP_TARGET = 0.03

#: calibration point: kn = 2000 -> max overlap 0.08 at eta_r = 47.5 (LF_DEM, N=500, phi=0.55)
_CAL_KN, _CAL_OVERLAP, _CAL_ETA = 2000.0, 0.08, 47.5


def initial_stiffness(phi: float, target: float = OVERLAP_TARGET, phi_m: float = 0.63,
                      kn_min: float = 1.0e4, kn_max: float = 2.0e5) -> float:
    """Starting kn for a run at volume fraction phi with max-overlap target ``target``.

    Uses eta_r ~ (1 - phi/phi_m)^-2 (phi_m = 0.63 is conservative for mu = 0.2 monodisperse)
    and kn proportional to eta_r; clamped to [kn_min, kn_max] and rounded to 2 digits.
    """
    x = min(phi / phi_m, 0.985)
    eta = (1.0 - x) ** -2
    kn = _CAL_KN * (_CAL_OVERLAP / target) * (eta / _CAL_ETA)
    kn = min(max(kn, kn_min), kn_max)
    digits = 10 ** (math.floor(math.log10(kn)) - 1)
    return float(round(kn / digits) * digits)


@dataclass
class TunerState:
    """What :class:`StiffnessTuner` remembers between decisions: the sampled maximum overlaps
    of the open window and the (nominal) strain at which that window opened."""

    samples: list = field(default_factory=list)
    window_start: float = 0.0

    def as_dict(self) -> dict:
        """Checkpoint form: the samples as a float64 array."""
        return {"samples": np.array(self.samples, dtype=np.float64),
                "window_start": float(self.window_start)}

    @classmethod
    def from_dict(cls, d: dict) -> TunerState:
        return cls(samples=[float(v) for v in np.atleast_1d(d["samples"])],
                   window_start=float(d["window_start"]))


@dataclass(frozen=True)
class StiffnessTuner:
    """Raise kn during the transient so that the sampled max overlap stays below target.

    ``update(strain, max_overlap, kn)`` returns a new kn or None. Decisions every ``window``
    strain from the mean of the sampled maxima in that window; kn is multiplied by
    (mean/ (0.8 target)) when mean > target, capped at ``factor_max`` per decision.
    The settings are frozen; the evolving part is a :class:`TunerState`, read with
    :meth:`state` and set with :meth:`restore` (checkpoints).
    """

    transient: float
    target: float = OVERLAP_TARGET
    window: float = 0.2
    factor_max: float = 4.0
    kn_max: float = 1.0e6
    _state: TunerState = field(default_factory=TunerState, init=False, repr=False,
                               compare=False)

    def state(self) -> TunerState:
        """A copy of the evolving state."""
        return TunerState(list(self._state.samples), self._state.window_start)

    def restore(self, state: TunerState) -> None:
        """Continue from ``state`` (as returned by :meth:`state`)."""
        self._state.samples[:] = [float(v) for v in state.samples]
        self._state.window_start = float(state.window_start)

    def update(self, strain: float, max_overlap: float, kn: float) -> float | None:
        st = self._state
        if strain > self.transient:
            return None
        st.samples.append(max_overlap)
        if strain - st.window_start < self.window:
            return None
        mean = sum(st.samples) / len(st.samples)
        st.samples.clear()
        st.window_start = strain
        if mean <= self.target:
            return None
        factor = min(mean / (0.8 * self.target), self.factor_max)
        return float(min(kn * factor, self.kn_max))
