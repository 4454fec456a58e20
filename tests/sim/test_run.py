"""Run driver (polysusp.sim.run) against a small deterministic stand-in engine.

The stand-in implements the engine interface the driver uses (polysusp.sim.engine_api.SimEngine,
checked member by member below) and has chaotic, state-dependent dynamics with an internal
memory variable, so any inexact restart or misplaced sample shows in the results.
"""

from __future__ import annotations

import inspect
import math
import os
import signal
import subprocess
import sys
import textwrap
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from polysusp.errors import SimulationError, UserError
from polysusp.sim.box import le_offset, wrap_positions
from polysusp.sim.checkpoint import CheckpointWarning, read_checkpoint, write_checkpoint
from polysusp.sim.output import TIMING_ATTRS, without_timing
from polysusp.sim.run import RunSpec, run_simulation

HERE = Path(__file__).resolve().parent


@dataclass(frozen=True)
class FakeParams:
    disp_max: float = 2e-3
    kn: float = 1e4
    kt: float = 5e3
    fail_at_strain: float = math.inf  # raise SimulationError once the strain passes this

    def as_attrs(self):
        return {f"param_{k}": v for k, v in asdict(self).items()}


class Crash(BaseException):
    """Stand-in for an abrupt end of the process."""


@dataclass
class FakeSample:
    eta_r: float
    N1: float
    N2: float
    Pi: float
    eta_r_hyd: float
    eta_r_con: float
    N1_hyd: float
    N1_con: float
    N2_hyd: float
    N2_con: float
    Pi_hyd: float
    Pi_con: float
    max_overlap: float
    mean_overlap: float
    contact_number: float
    S_hyd: np.ndarray
    S_con: np.ndarray


class FakeEngine:
    """Deterministic chaotic dynamics with the engine's interface (not physics).

    Class attributes (not parameters, so that they do not enter the run's fingerprint):
    ``crash_at_step`` raises :class:`Crash` at that step; ``sleep`` seconds per step.
    """

    crash_at_step = -1
    sleep = 0.0

    def __init__(self, x, a, box, params, strain=0.0, contacts=None, threads=1):
        assert contacts is None and threads >= 1
        self.x = np.array(x, dtype=np.float64)
        self.a = np.array(a, dtype=np.float64)
        self.box = tuple(float(b) for b in box)
        self.params = params
        self.strain = float(strain)
        self.n_steps = 0
        self.mem = np.zeros(len(self.a))
        self.n_samples_taken = 0  # sampling must not change the dynamics

    @property
    def s_le(self):
        return le_offset(self.strain, self.box[0], self.box[1])

    def _velocity(self):
        x, L = self.x, self.box[0]
        k = 2 * np.pi / L
        return np.stack([np.sin(k * x[:, 1] + self.mem), np.cos(k * x[:, 2] - 2 * self.mem),
                         np.sin(k * x[:, 0] + 3 * self.mem)], axis=1) * (1 + self.a[:, None])

    def step(self, max_dt=math.inf):
        p = self.params
        if self.sleep:
            time.sleep(self.sleep)
        if self.n_steps == self.crash_at_step:
            raise Crash
        v = self._velocity()
        vmax = float(np.sqrt((v**2).sum(axis=1)).max())
        dt = min(p.disp_max / vmax, p.disp_max, max_dt)
        self.x[:, 0] += dt * (self.x[:, 1] + v[:, 0])
        self.x[:, 1:] += dt * v[:, 1:]
        self.strain += dt
        wrap_positions(self.x, *self.box, self.s_le)
        self.mem = np.mod(self.mem + dt * 50 * np.sin(self.x[:, 0] * self.x[:, 2])
                          + dt * p.kn * 1e-3, 2 * np.pi)
        self.n_steps += 1
        if self.strain > p.fail_at_strain:
            raise SimulationError(f"fake overlap of particles 0 and 1 at strain {self.strain:.4g}")
        return dt

    def sample(self):
        self.n_samples_taken += 1
        v = self._velocity()
        n = len(self.a)
        sh = np.einsum("ij,ik->ijk", v, v) * self.a[:, None, None] ** 3
        sc = 0.5 * np.einsum("ij,ik->ijk", v, np.roll(v, 1, axis=0))
        sc = sc + np.transpose(sc, (0, 2, 1))
        vol = np.prod(self.box)
        six_pi = 6 * np.pi

        def rheo(s):
            s = six_pi * s.sum(axis=0) / vol
            return s[0, 1], s[0, 0] - s[1, 1], s[1, 1] - s[2, 2], -np.trace(s) / 3

        eh, n1h, n2h, pih = rheo(sh)
        ec, n1c, n2c, pic = rheo(sc)
        return FakeSample(
            eta_r=1 + eh + ec, N1=n1h + n1c, N2=n2h + n2c, Pi=pih + pic, eta_r_hyd=1 + eh,
            eta_r_con=ec, N1_hyd=n1h, N1_con=n1c, N2_hyd=n2h, N2_con=n2c, Pi_hyd=pih, Pi_con=pic,
            max_overlap=500 / self.params.kn * (1 + 0.1 * np.sin(self.mem).max()),
            mean_overlap=float(self.mem.mean()) * 1e-3,
            contact_number=float(np.sum(np.cos(self.mem) > 0)) * 2 / n, S_hyd=sh, S_con=sc)

    def set_stiffness(self, kn, kt=None):
        from dataclasses import replace

        self.params = replace(self.params, kn=kn, kt=kn / 2 if kt is None else kt)

    def get_state(self):
        return {"x": self.x.copy(), "a": self.a.copy(), "box": np.array(self.box),
                "strain": self.strain, "n_steps": self.n_steps, "mem": self.mem.copy()}

    @classmethod
    def from_state(cls, d, params, threads=1):
        eng = cls(d["x"], d["a"], d["box"], params, strain=d["strain"], threads=threads)
        eng.n_steps = int(d["n_steps"])
        eng.mem = np.array(d["mem"])
        return eng


def _members(proto):
    """Methods and properties a Protocol defines (data members such as ``params`` are
    annotations only; ``isinstance`` checks those)."""
    return [n for n in vars(proto) if not n.startswith("_")]


@pytest.mark.parametrize("engine", ["fake", "real"])
def test_engines_implement_the_driver_interface(engine):
    """FakeEngine and Engine have every member of SimEngine, methods with its signature."""
    from polysusp.sim.engine import Engine
    from polysusp.sim.engine_api import EngineParams, SimEngine
    from polysusp.sim.params import ModelParams

    cls = FakeEngine if engine == "fake" else Engine
    members = _members(SimEngine) + ["__init__"]
    assert {"step", "sample", "set_stiffness", "get_state", "from_state", "x", "strain",
            "s_le"} <= set(members)
    for name in members:
        want = inspect.getattr_static(SimEngine, name)
        have = inspect.getattr_static(cls, name, None)
        if isinstance(want, property):
            continue  # a property or a plain attribute; checked on an instance below
        assert have is not None, f"{cls.__name__} lacks {name}"
        assert type(have) is type(want), f"{cls.__name__}.{name}: {type(have)} vs {type(want)}"
        sig_want, sig_have = (inspect.signature(getattr(c, name)) for c in (SimEngine, cls))
        assert [(p.name, p.default) for p in sig_have.parameters.values()] == [
            (p.name, p.default) for p in sig_want.parameters.values()], name
    params = FakeParams() if engine == "fake" else ModelParams()
    assert isinstance(params, EngineParams)
    eng = cls(np.array([[1.0, 2.0, 3.0], [5.0, 5.0, 5.0]]), np.ones(2), (10, 10, 10), params)
    assert isinstance(eng, SimEngine)
    for name in members:
        getattr(eng, name)


def fake_spec(strain=0.3, params=None, **kw):
    """A 40-particle bidisperse RunSpec with a fixed initial configuration."""
    rng = np.random.default_rng(3)
    a = np.where(np.arange(40) < 25, 0.8, 1.4)
    L = 12.0
    x = rng.uniform(0, L, size=(40, 3))
    kw.setdefault("transient", 0.1)
    kw.setdefault("sample_interval", 0.01)
    return RunSpec(a=a, phi=0.3, strain=strain, params=params or FakeParams(), x=x,
                   box=(L, L, L), **kw)


def crashing(step):
    """FakeEngine subclass that raises Crash at ``step``."""
    return type("CrashingEngine", (FakeEngine,), {"crash_at_step": step})


def run(spec, path, engine_cls=FakeEngine, **kw):
    kw.setdefault("progress", False)
    return run_simulation(spec, path, engine_cls=engine_cls, **kw)


def assert_same_run(a, b, drop=()):
    """Run files ``a`` and ``b`` are identical but for what the runs cost (TIMING_ATTRS) and
    the attributes ``drop``."""
    with xr.open_dataset(a) as x, xr.open_dataset(b) as y:
        x, y = without_timing(x), without_timing(y)
        for ds in (x, y):
            for name in drop:
                ds.attrs.pop(name)
        assert x.identical(y)


def test_time_series_layout_and_first_sample(tmp_path):
    spec = fake_spec(snapshots=3)
    out = run(spec, tmp_path / "r.nc")
    with xr.open_dataset(out) as ds:
        assert ds.sizes["time"] == 31
        np.testing.assert_allclose(ds.strain.values, np.arange(31) * 0.01, rtol=0, atol=1e-12)
        # sample 0 is the given configuration before any step
        first = FakeEngine(spec.x, spec.a, spec.box, spec.params).sample()
        assert ds.eta_r.values[0] == first.eta_r and ds.N2_con.values[0] == first.N2_con
        assert np.isnan(ds.dt.values[0]) and ds.n_steps.values[0] == 0
        assert np.all(ds.dt.values[1:] > 0) and np.all(ds.dt.values[1:] <= 2e-3)
        assert np.all(np.diff(ds.n_steps.values) >= 1)
        for name in ("eta_r", "N1", "Pi_con", "max_overlap", "contact_number", "stress_hyd",
                     "pair_hist", "snapshot_x", "radius"):
            assert "units" in ds[name].attrs and "long_name" in ds[name].attrs, name
        assert ds.stress_hyd.dims == ("particle", "component")
        assert list(ds.component.values) == ["xx", "xy", "xz", "yy", "yz", "zz"]
        np.testing.assert_allclose(ds.snapshot_strain.values, [0.1, 0.2, 0.3], atol=1e-12)
        assert list(ds.pair.values) == ["ss", "ls", "ll"]
        for key in ("seed", "transient", "git_commit", "polysusp_version", "param_disp_max",
                    "run_strain", "sample_interval", "box_lx"):
            assert key in ds.attrs, key
        assert ds.attrs["transient"] == 0.1
        # the layer order of the last sample is that of the final (stored) configuration
        from polysusp.sim.structure import layer_structure_factor

        assert np.isfinite(ds.layer_order.values).all()
        assert ds.layer_order.values[-1] == layer_structure_factor(
            ds.snapshot_x.values[-1][:, 1], ds.attrs["box_ly"])[0]
    assert not (tmp_path / "r.nc.ckpt").exists()  # removed after success


def test_particle_averages_match_time_series(tmp_path):
    """<eta_r> over post-transient samples = 1 + sum_i <6 pi S_i,xy> / V (both parts)."""
    spec = fake_spec()
    with xr.open_dataset(run(spec, tmp_path / "r.nc")) as ds:
        after = ds.strain.values >= spec.transient - 1e-9
        assert ds.attrs["n_averaged_samples"] == after.sum() == 21
        vol = np.prod(spec.box)
        xy = list(ds.component.values).index("xy")
        hyd = ds.stress_hyd.values[:, xy].sum() / vol
        con = ds.stress_con.values[:, xy].sum() / vol
        np.testing.assert_allclose(ds.eta_r_hyd.values[after].mean(), 1 + hyd, rtol=1e-12)
        np.testing.assert_allclose(ds.eta_r_con.values[after].mean(), con, rtol=1e-12)
        assert int(ds.pair_hist.attrs["n_frames"]) == 21


def test_strain_zero_gives_single_sample(tmp_path):
    spec = fake_spec(strain=0.0, transient=2.0)
    with xr.open_dataset(run(spec, tmp_path / "r.nc")) as ds:
        assert ds.sizes["time"] == 1 and ds.strain.values[0] == 0.0
        assert ds.n_steps.values[0] == 0 and ds.attrs["n_averaged_samples"] == 1
        assert np.isfinite(ds.stress_hyd.values).all()


def test_same_inputs_same_bytes(tmp_path, monkeypatch):
    """The same inputs give the same run file but for its timing attributes, and the same
    bytes when the clocks read the same."""
    spec = fake_spec(snapshots=2)
    a, b = run(spec, tmp_path / "a.nc"), run(spec, tmp_path / "b.nc")
    assert_same_run(a, b)
    with xr.open_dataset(a) as x, xr.open_dataset(b) as y:
        assert x.attrs["cpu_seconds"] < y.attrs["cpu_seconds"]  # the same process, later
    import polysusp.sim.run as sim_run

    monkeypatch.setattr(sim_run, "process_seconds", lambda: (1.5, 2.5))
    a = run(spec, tmp_path / "c.nc").read_bytes()
    b = run(spec, tmp_path / "d.nc").read_bytes()
    assert a == b


def test_resume_after_crash_is_bit_identical(tmp_path):
    ref = run(fake_spec(), tmp_path / "ref.nc")
    out, ckpt = tmp_path / "r.nc", tmp_path / "r.nc.ckpt"
    with pytest.raises(Crash):
        run(fake_spec(checkpoint_every=0.002), out, engine_cls=crashing(120))
    assert not out.exists() and ckpt.exists()
    state = read_checkpoint(ckpt)
    assert 0 < state["engine"]["n_steps"] <= 120 and state["acc"]["k_next"] > 1
    run(fake_spec(), out, resume=True)
    assert_same_run(ref, out)
    with xr.open_dataset(ref) as r, xr.open_dataset(out) as o:
        assert r.attrs["n_attempts"] == 1 and o.attrs["n_attempts"] == 2
    assert not ckpt.exists()


class NoStepEngine(FakeEngine):
    """Raises Crash on any step: a resume that should not need one."""

    def step(self, max_dt):
        raise Crash


def test_kept_final_checkpoint_rewrites_lost_run_file_without_a_step(tmp_path):
    """The workflow's case: the run finished, the scheduler deleted its run file anyway."""
    ref = run(fake_spec(), tmp_path / "ref.nc")
    out, ckpt = tmp_path / "r.nc", tmp_path / "r.nc.ckpt"
    run(fake_spec(), out, keep_checkpoint=True)
    assert_same_run(out, ref)
    assert ckpt.exists()
    final = read_checkpoint(ckpt)
    assert final["acc"]["k_next"] == fake_spec().n_intervals + 1
    with xr.open_dataset(out) as ds:  # the final checkpoint holds the run file's timing
        assert final["timing"] == {k: ds.attrs[k] for k in TIMING_ATTRS}
    out.unlink()
    run(fake_spec(), out, resume=True, keep_checkpoint=True, engine_cls=NoStepEngine)
    assert_same_run(out, ref)
    assert ckpt.exists()
    with xr.open_dataset(out) as ds:  # the first attempt's seconds plus this one's
        assert ds.attrs["n_attempts"] == 2
        assert ds.attrs["cpu_seconds"] > final["timing"]["cpu_seconds"]
    run(fake_spec(), out, resume=True, engine_cls=NoStepEngine)  # without the flag: removed
    assert_same_run(out, ref)
    assert not ckpt.exists()


def test_remove_finished_checkpoints_keeps_unfinished_ones(tmp_path):
    from polysusp.sim.checkpoint import remove_finished_checkpoints

    done = tmp_path / "case~a" / "phi~0.50"
    done.mkdir(parents=True)
    for name in ("seed~1.nc", "seed~1.nc.ckpt", "seed~2.nc.ckpt"):
        (done / name).write_bytes(b"x")
    assert remove_finished_checkpoints(tmp_path) == 1
    assert sorted(p.name for p in done.iterdir()) == ["seed~1.nc", "seed~2.nc.ckpt"]
    assert remove_finished_checkpoints(tmp_path / "missing") == 0


def test_kn_tuning_during_transient_and_exact_resume(tmp_path):
    spec = fake_spec(strain=0.6, transient=0.5, tune_kn=True)
    ref = run(spec, tmp_path / "ref.nc")
    with xr.open_dataset(ref) as ds:
        kn = ds.kn.values
        assert kn[0] == 1e4 and ds.attrs["param_kn"] == 1e4
        after = ds.strain.values >= 0.5 - 1e-9  # averaged samples: one kn
        assert np.all(kn[after] == kn[-1]) and kn[-1] > 1e4  # raised, then fixed
        assert ds.attrs["kn_final"] == kn[-1] and ds.attrs["kt_final"] == kn[-1] / 2
        assert np.all(np.diff(kn) >= 0)
        assert ds.max_overlap.values[-1] < 0.03
    out = tmp_path / "r.nc"
    with pytest.raises(Crash):
        run(fake_spec(strain=0.6, transient=0.5, tune_kn=True, checkpoint_every=0.002), out,
            engine_cls=crashing(400))
    assert read_checkpoint(tmp_path / "r.nc.ckpt")["springs"]["kn"] > 1e4
    run(spec, out, resume=True)
    assert_same_run(ref, out)


def test_resume_without_checkpoint_starts_afresh(tmp_path):
    ref = run(fake_spec(), tmp_path / "ref.nc")
    out = run(fake_spec(), tmp_path / "r.nc", resume=True)
    assert_same_run(ref, out)
    with xr.open_dataset(out) as ds:
        assert ds.attrs["n_attempts"] == 1


def test_corrupt_checkpoint_is_ignored_with_warning(tmp_path):
    ref = run(fake_spec(), tmp_path / "ref.nc")
    out, ckpt = tmp_path / "r.nc", tmp_path / "r.nc.ckpt"
    with pytest.raises(Crash):
        run(fake_spec(checkpoint_every=1e-9), out, engine_cls=crashing(60))
    data = ckpt.read_bytes()
    ckpt.write_bytes(data[: len(data) // 2])  # truncated
    with pytest.warns(CheckpointWarning, match="truncated"):
        run(fake_spec(), out, resume=True)
    assert_same_run(ref, out)


def test_checkpoint_of_other_run_is_ignored(tmp_path):
    """A checkpoint left by a run with other inputs (e.g. changed options) is not used."""
    out = tmp_path / "r.nc"
    with pytest.raises(Crash):
        run(fake_spec(checkpoint_every=1e-9), out, engine_cls=crashing(30))
    other = fake_spec(sample_interval=0.02)
    with pytest.warns(CheckpointWarning, match="different inputs"):
        run(other, out, resume=True)
    assert_same_run(out, run(other, tmp_path / "ref.nc"))


def test_simulation_error_leaves_no_result_and_keeps_checkpoint(tmp_path):
    out, ckpt = tmp_path / "r.nc", tmp_path / "r.nc.ckpt"
    spec = fake_spec(params=FakeParams(fail_at_strain=0.03), checkpoint_every=1e-9)
    with pytest.raises(SimulationError, match="particles 0 and 1.*checkpoint kept.*no run file"):
        run(spec, out)
    assert not out.exists() and ckpt.exists()
    assert [p.name for p in tmp_path.iterdir()] == ["r.nc.ckpt"]  # no temporary leftovers


def test_progress_lines_when_not_a_tty(tmp_path):
    import io

    buf = io.StringIO()
    run(fake_spec(strain=1.0), tmp_path / "r.nc", progress=True, stream=buf)
    lines = [ln for ln in buf.getvalue().splitlines() if "%" in ln]
    assert 18 <= len(lines) <= 21
    assert "strain" in lines[0] and "eta_r" in lines[0] and "steps/s" in lines[0]
    assert "left" in lines[0] and lines[-1].lstrip("simulate: ").startswith("100.0%")


def test_spec_validation():
    with pytest.raises(UserError, match="transient"):
        fake_spec(strain=1.0, transient=1.0)
    with pytest.raises(UserError, match="multiple"):
        fake_spec(strain=0.305)
    with pytest.raises(UserError, match="strain"):
        fake_spec(strain=-1.0)
    with pytest.raises(UserError, match="positive"):
        RunSpec(a=np.array([1.0, -1.0]), phi=0.3, strain=1.0, params=FakeParams(), transient=0)
    with pytest.raises(UserError, match="phi"):
        RunSpec(a=np.ones(10), phi=0.8, strain=1.0, params=FakeParams(), transient=0)
    fake_spec(strain=0.0, transient=5.0)  # strain 0: transient irrelevant


SIGKILL_SCRIPT = textwrap.dedent("""
    import sys
    sys.path.insert(0, {here!r})
    from test_run import FakeParams, FakeEngine, fake_spec
    from polysusp.sim.run import run_simulation
    FakeEngine.sleep = {sleep}
    spec = fake_spec(strain=0.4, checkpoint_every=0.05)
    run_simulation(spec, sys.argv[1], resume=True, progress=False, engine_cls=FakeEngine)
""")


def test_sigkill_and_resume_bit_identical(tmp_path):
    """A process killed with SIGKILL mid-run and restarted gives the uninterrupted result."""
    ref = run(fake_spec(strain=0.4), tmp_path / "ref.nc")
    script = tmp_path / "job.py"
    script.write_text(SIGKILL_SCRIPT.format(here=str(HERE), sleep=0.001))
    out, ckpt = tmp_path / "r.nc", tmp_path / "r.nc.ckpt"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    rng = np.random.default_rng()
    for _attempt in range(2):  # kill twice at random points after the first checkpoint
        proc = subprocess.Popen([sys.executable, str(script), str(out)], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        t0 = time.monotonic()
        while not ckpt.exists() and time.monotonic() - t0 < 60 and proc.poll() is None:
            time.sleep(0.01)
        time.sleep(rng.uniform(0.05, 0.3))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        assert not out.exists(), "the run finished before it could be killed"
    before = read_checkpoint(ckpt)["engine"]["strain"]
    assert 0 < before < 0.4
    subprocess.run([sys.executable, str(script), str(out)], env=env, check=True, timeout=120)
    with xr.open_dataset(ref) as r, xr.open_dataset(out) as o:
        for name in r.data_vars:
            np.testing.assert_array_equal(r[name].values, o[name].values, err_msg=name)
        assert 2 <= o.attrs["n_attempts"] <= 3  # an attempt killed before its checkpoint: none
    assert_same_run(ref, out, drop=["git_commit"])  # others may commit between the processes


# ------------------------------------------------------------------ what a run cost
TIMING_SCRIPT = textwrap.dedent("""
    import sys
    sys.path.insert(0, {here!r})
    from test_run import FakeEngine, fake_spec
    from polysusp.sim.run import process_seconds, run_simulation
    before = process_seconds()  # start-up: the interpreter and the imports
    run_simulation(fake_spec(strain=0.3), sys.argv[1], progress=False, engine_cls=FakeEngine)
    print(*before)
""")


def test_run_file_records_cpu_and_wall_seconds_of_its_process(tmp_path):
    """cpu_seconds is the CPU time of the whole process, start-up included, wall_seconds the
    wall time since it started: bounded by what the parent measures of the child."""
    import resource

    script = tmp_path / "job.py"
    script.write_text(TIMING_SCRIPT.format(here=str(HERE)))
    out = tmp_path / "r.nc"
    one = {k: "1" for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                            "NUMBA_NUM_THREADS")}  # one thread: CPU <= wall
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path), **one}
    ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    res = subprocess.run([sys.executable, str(script), str(out)], env=env, check=True,
                         capture_output=True, text=True, timeout=300)
    wall = time.monotonic() - t0
    ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (ru1.ru_utime + ru1.ru_stime) - (ru0.ru_utime + ru0.ru_stime)
    cpu_before, wall_before = map(float, res.stdout.split())
    with xr.open_dataset(out) as ds:
        a = {k: ds.attrs[k] for k in TIMING_ATTRS}
    assert a["n_attempts"] == 1
    assert 0 < cpu_before < a["cpu_seconds"] <= cpu + 0.05, (a, cpu_before, cpu)
    assert a["cpu_seconds"] >= 0.6 * cpu  # after the run file is built: its writing, the exit
    assert 0 < wall_before < a["wall_seconds"] <= wall + 0.05, (a, wall_before, wall)
    assert a["cpu_seconds"] <= a["wall_seconds"] * 1 + 0.1  # one thread


def test_resumed_run_adds_the_seconds_of_earlier_attempts(tmp_path):
    """The checkpoint carries the CPU and wall seconds so far; a resume adds its own."""
    from polysusp.sim.run import process_seconds

    out, ckpt = tmp_path / "r.nc", tmp_path / "r.nc.ckpt"
    with pytest.raises(Crash):
        run(fake_spec(checkpoint_every=0.002), out, engine_cls=crashing(120))
    earlier = read_checkpoint(ckpt)["timing"]
    cpu0, wall0 = process_seconds()
    assert earlier["n_attempts"] == 1
    assert 0 < earlier["cpu_seconds"] <= cpu0 and 0 < earlier["wall_seconds"] <= wall0
    assert earlier["cpu_seconds"] <= earlier["wall_seconds"] * os.cpu_count() + 0.1
    run(fake_spec(), out, resume=True)
    cpu1, wall1 = process_seconds()
    with xr.open_dataset(out) as ds:
        a = dict(ds.attrs)
    assert a["n_attempts"] == 2
    assert earlier["cpu_seconds"] + cpu0 <= a["cpu_seconds"] <= earlier["cpu_seconds"] + cpu1
    assert (earlier["wall_seconds"] + wall0 <= a["wall_seconds"]
            <= earlier["wall_seconds"] + wall1)


def test_checkpoint_without_timing_gives_unknown_seconds(tmp_path):
    """A checkpoint written before the seconds were recorded: NaN (unknown), not too few."""
    out, ckpt = tmp_path / "r.nc", tmp_path / "r.nc.ckpt"
    with pytest.raises(Crash):
        run(fake_spec(checkpoint_every=0.002), out, engine_cls=crashing(120))
    payload = read_checkpoint(ckpt)
    del payload["timing"]
    write_checkpoint(ckpt, payload)
    run(fake_spec(), out, resume=True)
    assert_same_run(out, run(fake_spec(), tmp_path / "ref.nc"))
    with xr.open_dataset(out) as ds:
        assert np.isnan(ds.attrs["cpu_seconds"]) and np.isnan(ds.attrs["wall_seconds"])
        assert ds.attrs["n_attempts"] == 2


def test_without_timing_drops_the_timing_attributes_and_variables():
    ds = xr.Dataset({"eta_r": ("t", [1.0]), "cpu_seconds": ("seed", [2.0])},
                    attrs={"seed": 1, "cpu_seconds": 3.0, "wall_seconds": 4.0, "n_attempts": 1,
                           "cpu_model": "x", "numba_version": "1", "numpy_version": "2"})
    out = without_timing(ds)
    assert list(out.data_vars) == ["eta_r"] and out.attrs == {"seed": 1}
    assert "cpu_seconds" in ds and ds.attrs["n_attempts"] == 1  # the input is unchanged


def test_run_file_names_the_machine_its_cost_was_measured_on(tmp_path):
    """cpu_model and the numba and numpy versions of the process that ran it."""
    import platform

    import numba

    from polysusp.sim.output import MACHINE_ATTRS, machine_attrs

    with xr.open_dataset(run(fake_spec(), tmp_path / "r.nc")) as ds:
        got = {k: ds.attrs[k] for k in MACHINE_ATTRS}
    assert got == machine_attrs()
    assert got["numba_version"] == numba.__version__ and got["numpy_version"] == np.__version__
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.is_file() and "model name" in cpuinfo.read_text():
        assert got["cpu_model"] in cpuinfo.read_text()
    else:
        assert got["cpu_model"] in (platform.processor(), "unknown")


def real_spec(**kw):
    """A small bidisperse RunSpec for the real engine (random start from sim.initial)."""
    from polysusp.sim.params import ModelParams

    a = np.r_[np.full(34, 0.85), np.full(14, 1.35)]
    return RunSpec(a=a, phi=0.5, strain=0.1, transient=0.05, seed=4,
                   params=ModelParams(mu=0.2, kn=1e4), **kw)


def test_real_engine_crash_and_resume_bit_identical(tmp_path):
    """The same driver check with polysusp.sim.engine.Engine, a crash injected mid-run."""
    from polysusp.sim.engine import Engine

    class CrashingEngine(Engine):
        def step(self, max_dt=math.inf):
            if self.n_steps == 90:
                raise Crash
            return super().step(max_dt)

    ref = run(real_spec(snapshots=1), tmp_path / "ref.nc", engine_cls=Engine)
    out = tmp_path / "r.nc"
    with pytest.raises(Crash):
        run(real_spec(snapshots=1, checkpoint_every=0.02), out, engine_cls=CrashingEngine)
    assert 0 < read_checkpoint(tmp_path / "r.nc.ckpt")["engine"]["n_steps"] <= 90
    run(real_spec(snapshots=1), out, resume=True, engine_cls=Engine)
    assert_same_run(ref, out)
    with xr.open_dataset(ref) as r:
        assert r.sizes["time"] == 11 and r.attrs["n_steps_total"] > 90


# ------------------------------------------------------------------ precision-targeted runs
def _rel_error(ds, upto):
    """(relative error, dof) of the mean eta_r of the samples up to strain ``upto``."""
    from polysusp.stats import time_average

    keep = ds.strain.values <= upto + 1e-9
    st = time_average(ds.eta_r.values[keep], ds.strain.values[keep], ds.attrs["transient"])
    return st.err / abs(st.mean), st.dof


def test_target_error_run_is_the_fixed_run_of_the_length_it_stops_at(tmp_path):
    """The run stops at the first check (transient + whole CHECK_STRAINs) at or after
    --strain where the eta_r error estimate is decidable and <= the target; its data are
    those of the fixed-length run to that strain, and its snapshots end with the final
    configuration."""
    from polysusp.sim.run import CHECK_STRAIN

    lo, hi = 0.6, 3.1
    with xr.open_dataset(run(fake_spec(strain=hi), tmp_path / "l.nc")) as ds:
        checks = [round(0.1 + j * CHECK_STRAIN, 2) for j in range(1, 8)
                  if lo <= 0.1 + j * CHECK_STRAIN <= hi + 1e-9]
        errs = [_rel_error(ds, s) for s in checks]
    usable = [e if d >= 1 else np.inf for e, d in errs]
    # a target between the first check's error and a later one's: the stop is inside
    k = int(np.argmin(usable[1:-1])) + 1
    assert usable[k] < min(usable[:k]), "the stand-in's errors should fall somewhere"
    target = 0.5 * (usable[k] + min(usable[:k])) if np.isfinite(min(usable[:k])) \
        else 1.01 * usable[k]
    stop = checks[k]
    spec = fake_spec(strain=lo, max_strain=hi, target_error=target, snapshots=2)
    out = run(spec, tmp_path / "t.nc")
    fixed = run(fake_spec(strain=stop), tmp_path / "f.nc")
    fixed_snap = run(fake_spec(strain=stop, snapshots=1), tmp_path / "s.nc")
    with xr.open_dataset(out) as t, xr.open_dataset(fixed) as f, xr.open_dataset(fixed_snap) as s:
        assert t.attrs["stop_reason"] == "target_error" and t.attrs["run_strain"] == stop
        assert t.attrs["eta_r_rel_error"] == pytest.approx(errs[k][0], rel=1e-12)
        assert t.attrs["eta_r_error_dof"] == errs[k][1] >= 1
        assert t.attrs["eta_r_rel_error"] <= target
        assert t.attrs["target_error"] == target and t.attrs["max_strain"] == hi
        assert t.attrs["min_strain"] == lo
        assert t.drop_dims("snapshot").equals(f.drop_dims("snapshot"))  # not attributes
        assert stop > hi / 2 or len(t.snapshot_strain) == 1
        assert np.array_equal(t.snapshot_x.values[-1], s.snapshot_x.values[-1])
        assert f.attrs["stop_reason"] == "strain" and np.isnan(f.attrs["target_error"])
        assert f.attrs["eta_r_rel_error"] == pytest.approx(errs[k][0], rel=1e-12)


def test_unreached_target_stops_at_max_strain(tmp_path):
    spec = fake_spec(strain=0.6, max_strain=0.7, target_error=1e-6)
    with xr.open_dataset(run(spec, tmp_path / "t.nc")) as ds:
        assert ds.attrs["stop_reason"] == "max_strain" and ds.attrs["run_strain"] == 0.7
        assert ds.sizes["time"] == 71
        assert ds.attrs["eta_r_rel_error"] == pytest.approx(_rel_error(ds, 0.7)[0], rel=1e-12)
        assert ds.attrs["eta_r_rel_error"] > 1e-6


def test_target_error_run_resumes_bit_identical(tmp_path):
    kw = dict(strain=0.6, max_strain=1.1, target_error=0.02)
    ref = run(fake_spec(**kw), tmp_path / "ref.nc")
    out = tmp_path / "r.nc"
    with pytest.raises(Crash):
        run(fake_spec(checkpoint_every=0.002, **kw), out, engine_cls=crashing(150))
    run(fake_spec(**kw), out, resume=True)
    assert_same_run(ref, out)
    # a fixed-length run's checkpoint is not a targeted run's (and vice versa)
    assert fake_spec(**kw).fingerprint() != fake_spec(strain=0.6).fingerprint()


@pytest.mark.parametrize("kw, message", [
    (dict(target_error=0.05), "needs --max-strain"),
    (dict(max_strain=1.0), "give --target-error"),
    (dict(target_error=1.5, max_strain=1.0), r"in \(0, 1\)"),
    (dict(target_error=float("nan"), max_strain=1.0), r"in \(0, 1\)"),
    (dict(target_error=0.05, max_strain=0.2), "at least --strain"),
    (dict(target_error=0.05, max_strain=1.005), "multiple of --sample-interval"),
    (dict(target_error=0.05, max_strain=1.0), r"too short.*\(0\.6\)"),
])
def test_target_error_spec_validation(kw, message):
    with pytest.raises(UserError, match=message):
        fake_spec(**kw)


def _ar1(rng, n, rho, rel_sigma):
    """A stationary AR(1) series of mean 1 and standard deviation rel_sigma."""
    e = rng.normal(size=n) * rel_sigma * np.sqrt(1 - rho**2)
    x = np.empty(n)
    x[0] = rng.normal() * rel_sigma
    for i in range(1, n):
        x[i] = rho * x[i - 1] + e[i]
    return 1.0 + x


@pytest.mark.parametrize("least, overshoot", [(2.0, 1.6), (4.0, 1.35)])
def test_stopping_rule_on_correlated_noise(least, overshoot):
    """On AR(1) series (correlation time tau = 0.1 strain, fluctuation 25 %, so that the 5 %
    target needs T_5 = 2 tau 0.25^2 / 0.05^2 = 5 strain; blocks of 0.5 = 5 tau) the rule
    stops near T_5, and the actual rms error of the mean at the stop exceeds the target by
    at most ``overshoot``: stopping when a noisy estimate first dips below the target
    favours runs whose estimate is low (measured on two random streams: 1.31x and 1.43x with
    --strain at 4 blocks, 1.02x and 1.19x at 8 blocks; docs/simulator.md,
    "Precision-targeted runs")."""
    from polysusp.sim.run import stop_reason

    dt, tau = 0.01, 0.1
    rho = (2 * tau / dt - 1) / (2 * tau / dt + 1)  # tau_int = dt (1 + rho) / (2 (1 - rho))
    spec = RunSpec(a=np.ones(2), phi=0.3, strain=least, params=FakeParams(), x=np.zeros((2, 3)),
                   box=(5.0, 5.0, 5.0), transient=0.0, target_error=0.05, max_strain=20.0)
    n = spec.n_intervals + 1
    strain = np.arange(n) * dt
    rng = np.random.default_rng(1)
    stops, errors = [], []
    for _ in range(200):
        eta = _ar1(rng, n, rho, 0.25)
        for k in range(n):  # the driver asks after every sample
            why = stop_reason(spec, eta[: k + 1], strain[: k + 1])
            if why:
                break
        assert why == "target_error"
        assert k >= round(least / dt) and k % 50 == 0  # a check, not before --strain
        stops.append(strain[k])
        errors.append(eta[: k + 1].mean() - 1.0)
    rms = float(np.sqrt(np.mean(np.square(errors))))
    assert 0.05 < rms < overshoot * 0.05
    assert 3.0 < np.mean(stops) < 9.0
