"""What the run driver (:mod:`.run`) asks of an engine: a small typed interface.

:class:`polysusp.sim.engine.Engine` implements :class:`SimEngine`, and so does the
deterministic stand-in of the driver tests (tests/sim/test_run.py); a test checks that both
have every member with the signature given here. The driver uses nothing else of an engine.
A sample is an :class:`EngineSample` (a dataclass, the one list of its fields) or an object
with the same attributes.

Units as in :mod:`.engine`: lengths in a_ref, time = strain, stresses in eta0 gammadot,
per-particle stresslets in simulation units (6 pi eta0 gammadot a_ref^3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class EngineParams(Protocol):
    """Model parameters as the driver sees them: frozen, with contact springs ``kn``, ``kt``
    [6 pi eta0 a_ref gammadot] (replaced with ``dataclasses.replace`` on a resume of a tuned
    run) and a flat dict of run-file attributes."""

    kn: float
    kt: float

    def as_attrs(self) -> dict: ...


@dataclass
class EngineSample:
    """One stress sample: the time-series fields of :data:`.output.SERIES` that an engine
    measures (stresses in eta0 gammadot) and the per-particle stresslets (N, 3, 3).

    The one list of these fields: :class:`polysusp.sim.engine.Sample` extends this class
    (adding what only the engine reports); :data:`SAMPLE_SERIES` names its scalars, the series
    the driver fills from a sample (tests/sim/test_engine.py keeps the two in step)."""

    eta_r: float
    N1: float
    N2: float
    Pi: float
    eta_r_hyd: float
    N1_hyd: float
    N2_hyd: float
    Pi_hyd: float
    eta_r_con: float
    N1_con: float
    N2_con: float
    Pi_con: float
    max_overlap: float
    mean_overlap: float
    contact_number: float
    S_hyd: np.ndarray
    S_con: np.ndarray


#: the scalar fields of :class:`EngineSample`: the time series a sample fills in
SAMPLE_SERIES = tuple(f.name for f in fields(EngineSample) if f.name not in ("S_hyd", "S_con"))


@runtime_checkable
class SimEngine(Protocol):
    """A sheared periodic cell that steps, samples, changes its springs and saves its state.

    ``get_state()`` returns a checkpoint-ready dict (leaves: arrays and scalars) from which
    ``from_state`` rebuilds an engine that continues bit for bit; ``threads`` is the numba
    thread count the engine runs with.
    """

    params: EngineParams

    def __init__(self, x: np.ndarray, a: np.ndarray, box, params: EngineParams,
                 strain: float = 0.0, contacts=None, threads: int = 1) -> None: ...

    @property
    def x(self) -> np.ndarray:
        """Positions (N, 3) [a_ref]."""

    @property
    def a(self) -> np.ndarray:
        """Radii (N,) [a_ref]."""

    @property
    def box(self) -> tuple:
        """(Lx, Ly, Lz) [a_ref]."""

    @property
    def strain(self) -> float:
        """Accumulated strain."""

    @property
    def n_steps(self) -> int:
        """Steps taken since the start of the run."""

    @property
    def s_le(self) -> float:
        """Lees-Edwards offset [a_ref]."""

    def step(self, max_dt: float = math.inf) -> float:
        """Advance one step no longer than ``max_dt``; return its length [strain]."""

    def sample(self) -> EngineSample:
        """Stress of the current configuration."""

    def set_stiffness(self, kn: float, kt: float | None = None) -> None:
        """Replace the contact springs (kt None: kn/2)."""

    def get_state(self) -> dict:
        """Everything a bit-exact restart needs."""

    @classmethod
    def from_state(cls, d: dict, params: EngineParams, threads: int = 1) -> SimEngine:
        """An engine continuing from ``get_state()`` output."""
