"""The run driver: shear a configuration to a given strain, sample, checkpoint, write the run file.

Contract
--------
``run_simulation(spec, out_path, checkpoint_path=None, resume=False, progress=True)`` -> path of
the finished run file (netCDF, layout in docs/design.md "Run file", see :mod:`.output`).

* Samples are taken at the nominal strains ``k * sample_interval`` (k = 0 .. n), the last one
  at ``spec.strain``; every step is shortened (``engine.step(max_dt)``) so that the run lands
  on these strains. Sample 0 is the given configuration before any step, so ``strain = 0``
  gives the instantaneous stress of the initial configuration (docs/model.md §11.4).
* With ``tune_kn`` the contact stiffness is raised during the transient only
  (:mod:`.stiffness`), so the averaged part of the run has one fixed kn (series ``kn``).
* With ``target_error`` the run is precision-targeted: ``strain`` is then its least length and
  ``max_strain`` its cap. Every :data:`CHECK_STRAIN` of averaged samples from ``strain`` on,
  the relative standard error of the mean eta_r after the transient
  (:func:`polysusp.stats.time_average`, the same estimate the aggregation makes per run) is
  computed; the run ends at the first check where it is <= ``target_error`` and decidable
  (at least one degree of freedom), else at ``max_strain``. The run file records ``stop_reason``
  (``strain``, ``target_error`` or ``max_strain``), ``eta_r_rel_error`` and
  ``eta_r_error_dof`` (that estimate at the end, for every run) and the run's actual
  ``run_strain``. Snapshots not yet reached are
  dropped and the final configuration is stored as the last one. The stopping rule looks at
  the data only at the checks, but stopping at the first low estimate still favours
  runs whose error estimate fluctuated low (docs/simulator.md, "Precision-targeted runs").
* Samples at nominal strain >= ``transient`` enter the time-averaged per-particle stresslets and
  the pair histograms (:mod:`.pairhist`); with ``strain = 0`` the single sample is used.
* Every ``checkpoint_every`` seconds of wall time (and on SIGTERM, e.g. a cluster wall-time
  limit) the full state is written atomically to the checkpoint (:mod:`.checkpoint`): the
  engine state, the sample accumulators and counters. The driver draws no random numbers
  (the random initial configuration is regenerated from the seed only when starting afresh).
  ``resume=True`` continues from a valid checkpoint (none, a corrupt one or one written for
  other inputs: start afresh, with a warning for the latter two), and the run file then equals
  that of an uninterrupted run bit for bit except the timing attributes below
  (:data:`.output.TIMING_ATTRS`, :func:`.output.without_timing`), provided the engine's
  ``from_state`` restores its state exactly.
* The run file records what the run cost (attributes, :func:`process_seconds`):
  ``cpu_seconds``, the CPU time (``time.process_time()``: user + system of all the process's
  threads) of the process when the run file is built, so the interpreter's start-up and
  imports (about 2 CPU s) and the numba compilation are included, the writing of the file and
  the process's exit (about 0.5 CPU s) are not (the run is meant to be the
  only work of its process, ``polysusp simulate``; called within a longer process, e.g. a
  notebook or a test, it also counts what that process did before); ``wall_seconds``, the
  wall time since the process started (Linux: its start time in ``/proc/self/stat``, else
  since this module was imported); and ``n_attempts``, the number of processes whose work the
  file contains (1 + the resumes from a checkpoint). A resumed run adds the CPU and wall
  seconds stored in its checkpoint (those of the earlier attempts up to that checkpoint), so
  the CPU an attempt spent after its last checkpoint, and the time between attempts, are not
  counted; a checkpoint written before these were recorded makes them NaN (unknown).
* A :class:`~polysusp.errors.SimulationError` (NaN, runaway overlap, solver failure) ends the
  run: no run file is written and the last checkpoint is kept. After a successful run the
  checkpoint is removed, unless ``keep_checkpoint`` (the workflow's choice): then a final one
  is kept, from which a resume rewrites the run file at once.

Units: lengths in a_ref, time = strain, stresses in eta0 gammadot (docs/design.md).
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import math
import os
import signal
import sys
import tempfile
import threading
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..stats import ERROR_METHOD, time_average
from ..errors import SimulationError, UserError
from ..psd.moments import solid_volume
from .checkpoint import CheckpointWarning, read_checkpoint, write_checkpoint
from .engine_api import EngineParams, SimEngine
from .output import SERIES, build_run_dataset, tensor_components, write_run_file
from .pairhist import PairHistogram
from .progress import Progress
from .stiffness import OVERLAP_TARGET, StiffnessTuner, TunerState
from .structure import layer_structure_factor
from .threads import thread_count

SIX_PI = 6.0 * math.pi
SAMPLE_FIELDS = [name for name in SERIES if name not in ("dt", "n_steps", "kn", "layer_order")]


#: strain of averaged samples between two checks of a precision target [strain]
CHECK_STRAIN = 0.5

#: monotonic clock at this module's import: the process start where /proc is not available
_IMPORTED = time.monotonic()


def _wall_since_start() -> float:
    """Wall seconds since this process started: on Linux its start time (field 22 of
    ``/proc/self/stat``, clock ticks after boot) against ``CLOCK_BOOTTIME`` (the same clock,
    0.01 s resolution); elsewhere, or if that is unreadable or earlier than the import of this
    module, the time since that import."""
    since_import = time.monotonic() - _IMPORTED
    try:
        with open("/proc/self/stat", "rb") as fh:
            stat = fh.read()
        fields = stat[stat.rindex(b")") + 2:].split()  # fields from 3 (state) on
        started = int(fields[19]) / os.sysconf("SC_CLK_TCK")
        wall = time.clock_gettime(time.CLOCK_BOOTTIME) - started
    except (OSError, ValueError, IndexError, AttributeError):
        return since_import
    return wall if math.isfinite(wall) and wall >= since_import - 0.05 else since_import


def process_seconds() -> tuple[float, float]:
    """(CPU, wall) seconds of this process so far: ``time.process_time()`` (start-up and
    imports included) and :func:`_wall_since_start`."""
    return time.process_time(), _wall_since_start()


def _prior_timing(payload: dict | None) -> dict:
    """CPU and wall seconds and attempts of the earlier attempts a checkpoint holds (zeros
    when starting afresh; NaN seconds for a checkpoint written before they were recorded)."""
    if payload is None:
        return {"cpu_seconds": 0.0, "wall_seconds": 0.0, "n_attempts": 0}
    t = payload.get("timing")
    if not isinstance(t, dict):
        return {"cpu_seconds": math.nan, "wall_seconds": math.nan, "n_attempts": 1}
    return {"cpu_seconds": float(t["cpu_seconds"]), "wall_seconds": float(t["wall_seconds"]),
            "n_attempts": int(t["n_attempts"])}


def _timing(prior: dict) -> dict:
    """The timing attributes now: ``prior`` (:func:`_prior_timing`) plus this process."""
    cpu, wall = process_seconds()
    return {"cpu_seconds": prior["cpu_seconds"] + cpu,
            "wall_seconds": prior["wall_seconds"] + wall,
            "n_attempts": prior["n_attempts"] + 1}


@dataclass(frozen=True, eq=False)
class RunSpec:
    """Everything that defines one run (the run file is a function of it).

    a: radii (N,) [a_ref]; phi: volume fraction (for the random start, and recorded);
    strain: run length; params: the engine's ModelParams; seed: of the random configuration;
    transient: strain discarded from the averages (< strain unless strain = 0);
    sample_interval: strain between samples; x, box: initial positions (N, 3) and box
    (Lx, Ly, Lz) [a_ref] (None: random configuration from ``sim.initial``); snapshots: number
    of stored configurations (evenly spaced, the last at the end); checkpoint_every: wall
    seconds between checkpoints; write_config: LF_DEM file for the final configuration;
    pair_r_max [small radii] / pair_bin [small radii]: histogram range and cell size;
    metadata: extra attributes for the run file (radius source, delta, zeta, ...);
    tune_kn: raise kn (and kt in proportion) during the transient with
    :class:`polysusp.sim.stiffness.StiffnessTuner` so that the sampled maximum overlap stays
    below ``overlap_target``; kn is fixed after the transient (time series ``kn``);
    strain0: accumulated strain of the given configuration (its Lees-Edwards offset is
    ``strain0 * Ly mod Lx``); the run's strains (samples, transient) count from it.
    target_error: relative standard error of the mean eta_r at which a run may stop (None: a
    fixed-length run of ``strain``); max_strain: its cap (required with target_error).
    """

    a: np.ndarray
    phi: float
    strain: float
    params: EngineParams
    seed: int = 0
    transient: float = 2.0
    sample_interval: float = 0.01
    x: np.ndarray | None = None
    box: tuple | None = None
    snapshots: int = 0
    checkpoint_every: float = 300.0
    write_config: str | None = None
    pair_r_max: float | None = None
    pair_bin: float = 0.1
    metadata: dict = field(default_factory=dict)
    tune_kn: bool = False
    overlap_target: float = OVERLAP_TARGET
    strain0: float = 0.0
    target_error: float | None = None
    max_strain: float | None = None

    def __post_init__(self):
        a = np.ascontiguousarray(self.a, dtype=np.float64)
        object.__setattr__(self, "a", a)
        if a.ndim != 1 or a.size < 2:
            raise UserError(f"a run needs at least 2 particles (got {a.size}).")
        if not np.all(np.isfinite(a)) or not np.all(a > 0):
            raise UserError("all particle radii must be positive and finite; check the radius input.")
        if not (math.isfinite(self.strain) and self.strain >= 0):
            raise UserError(f"--strain must be >= 0 (got {self.strain}).")
        if not (math.isfinite(self.sample_interval) and self.sample_interval > 0):
            raise UserError(f"--sample-interval must be > 0 (got {self.sample_interval}).")
        if not (math.isfinite(self.transient) and self.transient >= 0):
            raise UserError(f"--transient must be >= 0 (got {self.transient}).")
        if self.strain > 0 and not self.transient < self.strain:
            raise UserError(f"--transient {self.transient:g} must be shorter than --strain "
                            f"{self.strain:g}; lower it or run longer.")
        self._check_multiple("--strain", self.strain)
        if self.max_strain is not None:
            self._check_multiple("--max-strain", self.max_strain)
        self._check_stopping()
        if self.x is None:
            if not (0.0 < self.phi < 0.74):
                raise UserError(f"--phi must lie in (0, 0.74) (got {self.phi}).")
        else:
            x = np.ascontiguousarray(self.x, dtype=np.float64)
            if x.shape != (a.size, 3):
                raise UserError(f"initial positions have shape {x.shape}, expected ({a.size}, 3).")
            if self.box is None or len(self.box) != 3 or not all(b > 0 for b in self.box):
                raise UserError("an initial configuration needs a box (Lx, Ly, Lz) > 0.")
            object.__setattr__(self, "x", x)
            object.__setattr__(self, "box", tuple(float(b) for b in self.box))
        if int(self.snapshots) < 0:
            raise UserError(f"--snapshots must be >= 0 (got {self.snapshots}).")
        if self.tune_kn and not self.overlap_target > 0:
            raise UserError(f"the overlap target must be > 0 (got {self.overlap_target}).")
        if not self.checkpoint_every > 0:
            raise UserError(f"--checkpoint-every must be > 0 seconds (got {self.checkpoint_every}).")

    def _check_multiple(self, name: str, value: float):
        """UserError unless ``value`` is a whole number of sample intervals."""
        n = value / self.sample_interval
        if abs(n - round(n)) > 1e-6 * max(1.0, n):
            raise UserError(f"{name} {value:g} must be a multiple of --sample-interval "
                            f"{self.sample_interval:g}.")

    def _check_stopping(self):
        """UserError for an inconsistent precision target (before any step is taken)."""
        if self.target_error is None:
            if self.max_strain is not None:
                raise UserError("--max-strain caps a precision-targeted run; give --target-error "
                                "too, or use --strain alone for a fixed length.")
            return
        if not (math.isfinite(self.target_error) and 0 < self.target_error < 1):
            raise UserError(f"--target-error is a relative error in (0, 1), e.g. 0.05 "
                            f"(got {self.target_error}).")
        if self.strain <= 0:
            raise UserError("--target-error needs --strain > 0 (the least run length).")
        if self.max_strain is None:
            raise UserError("--target-error needs --max-strain (the longest the run may go).")
        if not (math.isfinite(self.max_strain) and self.max_strain >= self.strain):
            raise UserError(f"--max-strain {self.max_strain:g} must be at least --strain "
                            f"{self.strain:g} (the least run length).")
        least = self.transient + CHECK_STRAIN
        if self.strain < least - 1e-9 * self.sample_interval:
            raise UserError(f"--strain {self.strain:g} is too short to judge a precision target: "
                            f"use at least the transient plus {CHECK_STRAIN:g} ({least:g}).")

    @property
    def n_particles(self) -> int:
        return int(self.a.size)

    @property
    def strain_cap(self) -> float:
        """Longest the run may go [strain]: ``max_strain`` if precision-targeted, else
        ``strain``."""
        return float(self.strain if self.target_error is None else self.max_strain)

    @property
    def n_intervals(self) -> int:
        """Number of sample intervals up to :attr:`strain_cap` (samples = n_intervals + 1)."""
        return round(self.strain_cap / self.sample_interval)

    @property
    def samples_per_check(self) -> int:
        """Averaged samples between two checks of the precision target (at least 1)."""
        return max(1, round(CHECK_STRAIN / self.sample_interval))

    def is_averaged(self, k: int) -> bool:
        """Whether sample ``k`` lies after the transient (enters the averages)."""
        return self.nominal_strain(k) >= self.effective_transient - 1e-9 * self.sample_interval

    @functools.cached_property
    def first_averaged(self) -> int:
        """Index of the first sample after the transient (the averaged samples follow it)."""
        k = max(0, math.floor(self.effective_transient / self.sample_interval) - 1)
        while not self.is_averaged(k):
            k += 1
        return k

    @property
    def effective_transient(self) -> float:
        """Transient used for averages (0 for a strain-0 run)."""
        return 0.0 if self.strain == 0 else float(self.transient)

    def nominal_strain(self, k: int) -> float:
        """Run strain of sample ``k`` (exactly :attr:`strain_cap` for the last one)."""
        return self.strain_cap if k == self.n_intervals else k * float(self.sample_interval)

    def snapshot_indices(self) -> list[int]:
        """Sample indices of the stored snapshots (evenly spaced, the last at the end)."""
        k, n = int(self.snapshots), self.n_intervals
        return sorted({round(n * (j + 1) / k) for j in range(k)}) if k else []

    def param_attrs(self) -> dict:
        return dict(self.params.as_attrs())

    def attrs(self) -> dict:
        """Attributes of the run file (parameters, seed, run settings, metadata)."""
        d = {
            "seed": int(self.seed), "phi": float(self.phi), "n_particles": self.n_particles,
            "run_strain": float(self.strain), "transient": self.effective_transient,
            "sample_interval": float(self.sample_interval),
            "initial_configuration": "given" if self.x is not None else "random (sim.initial)",
            "initial_strain": float(self.strain0),
            "kn_tuned": bool(self.tune_kn),
            "overlap_target": float(self.overlap_target) if self.tune_kn else math.nan,
            "target_error": math.nan if self.target_error is None else float(self.target_error),
            "max_strain": math.nan if self.max_strain is None else float(self.max_strain),
            "min_strain": float(self.strain) if self.target_error is not None else math.nan,
        }
        d.update(self.param_attrs())
        d.update({k: v for k, v in self.metadata.items()})
        return d

    def fingerprint(self) -> str:
        """SHA-256 over everything that determines the result (checkpoint compatibility)."""
        h = hashlib.sha256()
        h.update(self.a.tobytes())
        if self.x is not None:
            h.update(self.x.tobytes())
            h.update(repr(self.box).encode())
        items = sorted(self.param_attrs().items())
        h.update(repr(items).encode())
        h.update(repr((float(self.phi), float(self.strain), int(self.seed), float(self.transient),
                       float(self.sample_interval), int(self.snapshots), self.pair_r_max,
                       float(self.pair_bin), bool(self.tune_kn),
                       float(self.overlap_target), float(self.strain0))).encode())
        if self.target_error is not None:  # fixed-length runs keep their fingerprints
            h.update(repr((float(self.target_error), float(self.max_strain),
                           float(CHECK_STRAIN), ERROR_METHOD)).encode())
        return h.hexdigest()


class _Accumulators:
    """Time series, per-particle stress sums, pair histogram and snapshots of a run."""

    def __init__(self, spec: RunSpec, box):
        n_samp, n = spec.n_intervals + 1, spec.n_particles
        self.series = {name: np.full(n_samp, np.nan) for name in SERIES}
        self.strain = np.full(n_samp, np.nan)
        self.k_next = 0
        self.last_dt = math.nan
        self.s_hyd = np.zeros((n, 3, 3))
        self.s_con = np.zeros((n, 3, 3))
        self.n_avg = 0
        self.snap_idx = spec.snapshot_indices()
        self.snap_x = np.full((len(self.snap_idx), n, 3), np.nan)
        self.snap_strain = np.full(len(self.snap_idx), np.nan)
        self.pair = PairHistogram.for_radii(spec.a, box, r_max=spec.pair_r_max,
                                            bin_width=spec.pair_bin)
        self.stop_reason: str | None = None
        self.tuner = None
        if spec.tune_kn and spec.effective_transient > 0:
            self.tuner = StiffnessTuner(transient=spec.effective_transient,
                                        target=spec.overlap_target)

    def taken(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """(series ``name``, run strain) of the samples taken so far."""
        return self.series[name][: self.k_next], self.strain[: self.k_next]

    def get_state(self) -> dict:
        d = {
            "series": dict(self.series), "strain": self.strain, "k_next": int(self.k_next),
            "last_dt": float(self.last_dt), "s_hyd": self.s_hyd, "s_con": self.s_con,
            "n_avg": int(self.n_avg), "snap_x": self.snap_x, "snap_strain": self.snap_strain,
            "pair": self.pair.get_state(), "stop_reason": self.stop_reason or "",
        }
        if self.tuner is not None:
            d["tuner"] = self.tuner.state().as_dict()
        return d

    def set_state(self, d: dict):
        for name in SERIES:  # a series added after the checkpoint was written stays NaN
            if name in d["series"]:
                self.series[name] = np.array(d["series"][name], dtype=np.float64)
        self.strain = np.array(d["strain"], dtype=np.float64)
        self.k_next = int(d["k_next"])
        self.last_dt = float(d["last_dt"])
        self.s_hyd = np.array(d["s_hyd"], dtype=np.float64)
        self.s_con = np.array(d["s_con"], dtype=np.float64)
        self.n_avg = int(d["n_avg"])
        self.snap_x = np.array(d["snap_x"], dtype=np.float64).reshape(self.snap_x.shape)
        self.snap_strain = np.array(d["snap_strain"], dtype=np.float64).reshape(self.snap_strain.shape)
        self.pair.set_state(d["pair"])
        self.stop_reason = str(d.get("stop_reason", "")) or None
        if self.tuner is not None:
            self.tuner.restore(TunerState.from_dict(d["tuner"]))


def _initial_state(spec: RunSpec):
    """Initial positions and box: the given ones, or a seeded random configuration."""
    if spec.x is not None:
        return spec.x.copy(), spec.box
    from .initial import random_configuration

    x, box = random_configuration(spec.a, spec.phi, spec.seed)
    return np.ascontiguousarray(x, dtype=np.float64), tuple(float(b) for b in box)


def _take_sample(spec: RunSpec, engine: SimEngine, acc: _Accumulators):
    k = acc.k_next
    smp = engine.sample()
    for name in SAMPLE_FIELDS:
        acc.series[name][k] = float(getattr(smp, name))
    acc.series["dt"][k] = acc.last_dt
    acc.series["n_steps"][k] = float(engine.n_steps)
    acc.series["kn"][k] = float(engine.params.kn)
    acc.series["layer_order"][k] = layer_structure_factor(np.asarray(engine.x)[:, 1],
                                                          float(engine.box[1]))[0]
    acc.strain[k] = float(engine.strain) - spec.strain0
    if not math.isfinite(acc.series["eta_r"][k]):
        raise SimulationError(f"non-finite stress (eta_r = {acc.series['eta_r'][k]}) at strain "
                              f"{engine.strain:.6g}, step {engine.n_steps}; lower --disp-max or "
                              f"raise --kn.")
    averaged = spec.is_averaged(k)
    if averaged:
        acc.s_hyd += np.asarray(smp.S_hyd, dtype=np.float64)
        acc.s_con += np.asarray(smp.S_con, dtype=np.float64)
        acc.n_avg += 1
        acc.pair.compute(engine.x, engine.a, engine.box, float(engine.s_le))
    if k in acc.snap_idx:
        j = acc.snap_idx.index(k)
        acc.snap_x[j] = np.asarray(engine.x, dtype=np.float64)
        acc.snap_strain[j] = float(engine.strain) - spec.strain0
    acc.k_next = k + 1
    if acc.tuner is not None and not averaged:  # every averaged sample sees the final kn
        kn = float(engine.params.kn)
        new = acc.tuner.update(spec.nominal_strain(k), float(smp.max_overlap), kn)
        if new is not None and new != kn:
            engine.set_stiffness(new, float(engine.params.kt) * new / kn)
    return smp


def _n_averaged(spec: RunSpec, n_samples: int) -> int:
    """Averaged samples among the first ``n_samples`` (a suffix: those after the transient)."""
    return max(0, n_samples - spec.first_averaged)


def eta_rel_error(spec: RunSpec, eta_r: np.ndarray, strain: np.ndarray) -> tuple[float, float]:
    """Relative standard error of the mean eta_r after the transient and its degrees of
    freedom (:func:`polysusp.stats.time_average`), from the samples ``eta_r`` taken so far at
    run strains ``strain``; (NaN, 0) with fewer than 4 averaged samples: not estimable."""
    if _n_averaged(spec, len(strain)) < 4:
        return math.nan, 0.0
    est = time_average(eta_r, strain, spec.effective_transient)
    if est.mean == 0:
        return math.nan, 0.0
    return est.err / abs(est.mean), est.dof


def _meets_target(spec: RunSpec, eta_r: np.ndarray, strain: np.ndarray) -> bool:
    rel, dof = eta_rel_error(spec, eta_r, strain)
    return dof >= 1.0 and rel <= spec.target_error


def stop_reason(spec: RunSpec, eta_r: np.ndarray, strain: np.ndarray) -> str | None:
    """Why the run ends after its samples ``eta_r`` at ``strain`` (the last one just taken),
    or None if it goes on; the rule of the module docstring."""
    k = len(strain) - 1
    if (spec.target_error is not None
            and spec.nominal_strain(k) >= spec.strain - 1e-9 * spec.sample_interval
            and (_n_averaged(spec, len(strain)) - 1) % spec.samples_per_check == 0
            and _meets_target(spec, eta_r, strain)):
        return "target_error"
    if k >= spec.n_intervals:
        return "strain" if spec.target_error is None else "max_strain"
    return None


class _TermFlag:
    """Turn SIGTERM into a flag checked between steps (main thread only)."""

    def __init__(self):
        self.set = False
        self._old = None

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            self._old = signal.signal(signal.SIGTERM, self._handler)
        return self

    def _handler(self, signum, frame):
        self.set = True

    def __exit__(self, *exc):
        if self._old is not None:
            signal.signal(signal.SIGTERM, self._old)
        return False


def _ckpt_payload(spec: RunSpec, engine: SimEngine, acc: _Accumulators, timing: dict) -> dict:
    """Checkpoint contents; ``timing``: :func:`_timing` at the moment it is written (restored
    by :func:`_prior_timing`, not part of the fingerprint)."""
    springs = {"kn": float(engine.params.kn), "kt": float(engine.params.kt)}
    return {"fingerprint": spec.fingerprint(), "engine": engine.get_state(),
            "acc": acc.get_state(), "springs": springs, "timing": dict(timing)}


def _resume_params(spec: RunSpec, payload: dict):
    """The model parameters in force when the checkpoint was written (kn may be tuned)."""
    if not spec.tune_kn:
        return spec.params
    springs = payload["springs"]
    return dataclasses.replace(spec.params, kn=springs["kn"], kt=springs["kt"])


def _write_final_config(spec: RunSpec, engine: SimEngine, path):
    """The final configuration in LF_DEM format (its ``disp`` is the Lees-Edwards offset)."""
    from . import io as sim_io

    Path(path).parent.mkdir(parents=True, exist_ok=True)
    a, box = np.asarray(engine.a), tuple(float(b) for b in engine.box)
    phi = float(solid_volume(a) / np.prod(box))
    sim_io.write_lfdem_config(path, np.asarray(engine.x), a, box, phi,
                              disp=float(engine.s_le))


def _check_writable(*paths):
    """Fail early (UserError) if an output directory cannot be created or written."""
    for path in paths:
        if path is None:
            continue
        d = Path(path).parent
        try:
            d.mkdir(parents=True, exist_ok=True)
            with tempfile.TemporaryFile(dir=d):
                pass
        except OSError as exc:
            raise UserError(f"cannot write to {d} (for {Path(path).name}): {exc.strerror}; "
                            f"choose another output location.") from None


def run_simulation(spec: RunSpec, out_path, checkpoint_path=None, resume: bool = False,
                   progress: bool = True, *, keep_checkpoint: bool = False, threads: int = 1,
                   engine_cls: type[SimEngine] | None = None, stream=None) -> Path:
    """Run ``spec`` and write the run file ``out_path``; see the module docstring.

    checkpoint_path: default ``<out_path>.ckpt``. keep_checkpoint: write a final checkpoint
    before the run file and keep it, so that a resume after the run file was lost (a scheduler
    that reports a finished job as failed and deletes its output) rewrites it without a step;
    :func:`.checkpoint.remove_finished_checkpoints` cleans up. threads: numba threads of the
    engine (checked here, set by the engine). engine_cls: the engine class, a
    :class:`.engine_api.SimEngine` (default :class:`polysusp.sim.engine.Engine`; tests pass a
    stand-in). stream: progress output (default stderr).
    """
    threads = thread_count(threads)
    out_path = Path(out_path)
    ckpt = Path(checkpoint_path) if checkpoint_path else out_path.with_name(out_path.name + ".ckpt")
    stream = stream if stream is not None else sys.stderr
    if engine_cls is None:
        from .engine import Engine as engine_cls
    _check_writable(out_path, ckpt, spec.write_config)

    payload = read_checkpoint(ckpt) if resume else None
    if payload is not None and payload.get("fingerprint") != spec.fingerprint():
        warnings.warn(f"ignoring checkpoint {ckpt}: it belongs to a run with different inputs "
                      f"(options or radii changed); the run starts from the beginning",
                      CheckpointWarning, stacklevel=2)
        payload = None
    prior = _prior_timing(payload)
    if payload is not None:
        engine = engine_cls.from_state(payload["engine"], _resume_params(spec, payload),
                                       threads=threads)
        acc = _Accumulators(spec, tuple(engine.box))
        acc.set_state(payload["acc"])
        print(f"simulate: resuming from {ckpt} at strain {engine.strain:.6g} "
              f"(sample {acc.k_next} of {spec.n_intervals + 1})", file=stream, flush=True)
    else:
        if resume:
            print(f"simulate: no usable checkpoint {ckpt}; starting from the beginning",
                  file=stream, flush=True)
        x0, box = _initial_state(spec)
        engine = engine_cls(x0, spec.a, box, spec.params, strain=spec.strain0,
                            threads=threads)
        acc = _Accumulators(spec, box)

    tol = 1e-9 * spec.sample_interval
    bar = Progress(spec.strain_cap, start_strain=float(engine.strain) - spec.strain0, enabled=progress,
                   stream=stream)
    eta_now = acc.series["eta_r"][acc.k_next - 1] if acc.k_next > 0 else math.nan
    last_ckpt = time.monotonic()
    t_start = time.monotonic()
    steps_start = int(engine.n_steps)
    try:
        with _TermFlag() as term:
            while acc.stop_reason is None and acc.k_next <= spec.n_intervals:
                target = spec.strain0 + spec.nominal_strain(acc.k_next)
                room = target - float(engine.strain)
                if room <= tol:
                    eta_now = _take_sample(spec, engine, acc).eta_r
                    acc.stop_reason = stop_reason(spec, *acc.taken("eta_r"))
                else:
                    try:
                        dt = float(engine.step(room))
                    except (FloatingPointError, ArithmeticError, np.linalg.LinAlgError) as exc:
                        raise SimulationError(f"numerical failure at strain {engine.strain:.6g}, "
                                              f"step {engine.n_steps}: {exc}") from exc
                    if not (dt > 0 and math.isfinite(dt)):
                        raise SimulationError(f"time step {dt} at strain {engine.strain:.6g}, "
                                              f"step {engine.n_steps}: the run cannot advance.")
                    if dt < room * (1.0 - 1e-12):  # not shortened to hit the sample strain
                        acc.last_dt = dt
                    bar.update(float(engine.strain) - spec.strain0, float(eta_now),
                               int(engine.n_steps))
                now = time.monotonic()
                if term.set or now - last_ckpt >= spec.checkpoint_every:
                    write_checkpoint(ckpt, _ckpt_payload(spec, engine, acc, _timing(prior)))
                    last_ckpt = now
                    if term.set:
                        print(f"simulate: SIGTERM at strain {engine.strain:.6g}; checkpoint "
                              f"written to {ckpt}", file=stream, flush=True)
                        raise KeyboardInterrupt
    except SimulationError as exc:
        keep = f" (last checkpoint kept: {ckpt})" if ckpt.exists() else ""
        raise SimulationError(f"{exc}{keep}; no run file written.") from exc
    finally:
        bar.close()

    wall = time.monotonic() - t_start
    steps = int(engine.n_steps) - steps_start
    if wall > 0 and spec.strain > 0:
        print(f"simulate: {steps} steps in {wall:.1f} s ({steps / wall:.1f} steps/s)",
              file=stream, flush=True)
    err = eta_rel_error(spec, *acc.taken("eta_r"))
    if spec.target_error is not None:
        print(f"simulate: stopped at strain {spec.nominal_strain(acc.k_next - 1):g} "
              f"({acc.stop_reason}): eta_r relative error {err[0]:.3g} ({err[1]:g} degrees of "
              f"freedom), target {spec.target_error:g}", file=stream, flush=True)
    if spec.write_config:
        _write_final_config(spec, engine, spec.write_config)
    timing = _timing(prior)
    ds = _dataset(spec, engine, acc, err, timing)
    if keep_checkpoint and (payload is None or steps > 0):  # else the one on disk is final
        write_checkpoint(ckpt, _ckpt_payload(spec, engine, acc, timing))
    write_run_file(ds, out_path)
    if ckpt.exists() and not keep_checkpoint:
        ckpt.unlink()
    return out_path


def _truncated(spec: RunSpec, acc: _Accumulators, engine: SimEngine):
    """(strain, series, snapshot_x, snapshot_strain) of the samples taken: a run that stopped
    at its precision target keeps the snapshots it reached and stores its final configuration
    (that of its last sample) as the last one."""
    k = acc.k_next
    series = {name: v[:k] for name, v in acc.series.items()}
    taken = [j for j, idx in enumerate(acc.snap_idx) if idx < k]
    snap_x, snap_strain = acc.snap_x[taken], acc.snap_strain[taken]
    if acc.snap_idx and (k - 1) not in acc.snap_idx:
        snap_x = np.concatenate([snap_x, np.asarray(engine.x, dtype=np.float64)[None]])
        snap_strain = np.append(snap_strain, acc.strain[k - 1])
    return acc.strain[:k], series, snap_x, snap_strain


def _dataset(spec: RunSpec, engine: SimEngine, acc: _Accumulators,
             eta_r_error: tuple[float, float], timing: dict):
    """The run Dataset; ``timing``: the attributes of :func:`_timing` (module docstring)."""
    n_avg = max(acc.n_avg, 1)
    s_hyd = tensor_components(acc.s_hyd * (SIX_PI / n_avg))
    s_con = tensor_components(acc.s_con * (SIX_PI / n_avg))
    if acc.n_avg == 0:
        s_hyd[:] = np.nan
        s_con[:] = np.nan
    box = tuple(float(b) for b in engine.box)
    attrs = spec.attrs()
    attrs.update({"box_lx": box[0], "box_ly": box[1], "box_lz": box[2],
                  "phi_actual": float(solid_volume(spec.a) / np.prod(box)),
                  "n_averaged_samples": int(acc.n_avg), "n_steps_total": int(engine.n_steps),
                  "kn_final": float(engine.params.kn), "kt_final": float(engine.params.kt),
                  "run_strain": spec.nominal_strain(acc.k_next - 1),
                  "stop_reason": acc.stop_reason or "strain",
                  "eta_r_rel_error": eta_r_error[0], "eta_r_error_dof": eta_r_error[1],
                  "error_method": ERROR_METHOD,
                  "cpu_seconds": float(timing["cpu_seconds"]),
                  "wall_seconds": float(timing["wall_seconds"]),
                  "n_attempts": int(timing["n_attempts"])})
    strain, series, snap_x, snap_strain = _truncated(spec, acc, engine)
    return build_run_dataset(
        strain=strain, series=series, radius=spec.a, stress_hyd=s_hyd, stress_con=s_con,
        n_avg=acc.n_avg, pair=acc.pair.result() if acc.pair.n_frames else None,
        snapshot_x=snap_x, snapshot_strain=snap_strain, attrs=attrs,
    )
