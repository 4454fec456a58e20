"""``polysusp simulate`` with the real engine: runs, bad options, failures, kill and resume."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr

from polysusp.cli import main

from .conftest import STATIC_LFDEM as STATIC
from .conftest import STATIC as STATIC_REF


def _options(params: dict) -> list[str]:
    """Command-line options of a reference case's engine parameters."""
    return [t for k, v in params.items() for t in (f"--{k.replace('_', '-')}", str(v))]


def _functions(case: dict) -> tuple:
    return tuple(case[v] for v in ("eta_r", "N1", "N2", "Pi"))


def simulate(*args) -> int:
    return main(["simulate", *map(str, args)])


def test_short_mono_run(tmp_path, capsys):
    out = tmp_path / "r.nc"
    assert simulate("--mono", "--n", 40, "--phi", 0.5, "--strain", 0.1, "--no-progress",
                    "--snapshots", 2, "-o", out) == 0
    with xr.open_dataset(out) as ds:
        assert ds.sizes["time"] == 11 and ds.sizes["particle"] == 40
        assert np.all(np.isfinite(ds.eta_r)) and np.all(ds.eta_r > 1)
        np.testing.assert_allclose(ds.eta_r, ds.eta_r_hyd + ds.eta_r_con, rtol=1e-12)
        assert ds.attrs["transient"] == 0.05 and ds.attrs["param_mu"] == 0.2
        assert ds.attrs["param_springs"] == "implicit" and ds.attrs["param_solver_tol"] == 1e-3
        assert ds.attrs["param_solver_reduction"] == 0.03 and ds.attrs["param_disp_max"] == 2e-3
        assert ds.attrs["kn_rule"].startswith("sim.stiffness.initial_stiffness")
        assert ds.snapshot_x.shape == (2, 40, 3) and np.all(np.isfinite(ds.snapshot_x))
        vol = ds.attrs["box_lx"] * ds.attrs["box_ly"] * ds.attrs["box_lz"]
        after = ds.strain.values >= 0.05 - 1e-12
        eta_from_particles = 1 + (ds.stress_hyd.sel(component="xy").sum()
                                  + ds.stress_con.sel(component="xy").sum()) / vol
        np.testing.assert_allclose(eta_from_particles, ds.eta_r.values[after].mean(), rtol=1e-10)
    assert not (tmp_path / "r.nc.ckpt").exists()
    assert "wrote" in capsys.readouterr().err


@pytest.mark.parametrize("case", [c for c in STATIC_REF["case"]
                                  if set(c["params"]) == {"sd_coeff", "rot_stresslet"}
                                  and c["params"]["rot_stresslet"] == "lfdem"])
def test_static_check_from_lfdem_config(tmp_path, case):
    """docs/model.md §11.4: eta_r of the 200-particle LF_DEM configuration at strain 0 (PCG)."""
    out = tmp_path / "s.nc"
    assert simulate("--init-config", STATIC, "--strain", 0, "--mu", 0, *_options(case["params"]),
                    "--no-progress", "-o", out) == 0
    with xr.open_dataset(out) as ds:
        assert ds.sizes["time"] == 1 and ds.attrs["n_particles"] == 200
        assert round(float(ds.eta_r[0]), 6) == case["eta_r"]
        assert ds.attrs["phi"] == pytest.approx(STATIC_REF["phi"], abs=1e-4)
        assert ds.attrs["initial_strain"] == 0.0


@pytest.mark.parametrize("case", [c for c in STATIC_REF["case"]
                                  if c["params"]["sd_coeff"] == 1e-12])
def test_static_check_all_functions_direct_solver(tmp_path, case):
    """docs/model.md §11.4 table (sd_coeff 1e-12), every printed digit, with the direct solver."""
    out = tmp_path / "s.nc"
    assert simulate("--init-config", STATIC, "--strain", 0, "--mu", 0, *_options(case["params"]),
                    "--solver", "direct", "--no-progress", "-o", out) == 0
    with xr.open_dataset(out) as ds:
        got = tuple(round(float(ds[v][0]), 6) for v in ("eta_r", "N1", "N2", "Pi"))
        assert got == _functions(case)


def a_kn(path) -> float:
    with xr.open_dataset(path) as ds:
        return float(ds.kn[-1])


def test_write_config_continues_the_run(tmp_path):
    """The final configuration (with its Lees-Edwards offset) read back gives the same stress."""
    conf = tmp_path / "final.dat"
    assert simulate("--mono", "--n", 40, "--phi", 0.5, "--strain", 0.1, "--mu", 0, "--seed", 3,
                    "--solver", "direct", "--no-progress", "--write-config", conf,
                    "-o", tmp_path / "a.nc") == 0
    head = conf.read_text().splitlines()[1].split()
    assert float(head[-1]) > 0  # disp = LE offset after strain 0.1
    assert simulate("--init-config", conf, "--strain", 0, "--mu", 0, "--no-progress",
                    "--solver", "direct", "--kn", a_kn(tmp_path / "a.nc"),
                    "-o", tmp_path / "b.nc") == 0
    with xr.open_dataset(tmp_path / "a.nc") as a, xr.open_dataset(tmp_path / "b.nc") as b:
        assert b.attrs["initial_strain"] == pytest.approx(0.1, abs=1e-9)
        for name in ("eta_r", "N1", "N2", "Pi", "contact_number", "max_overlap"):
            np.testing.assert_allclose(b[name][0], a[name][-1], rtol=1e-9, atol=1e-12,
                                       err_msg=name)


def test_radius_sources(tmp_path):
    txt = tmp_path / "radii.txt"
    np.savetxt(txt, np.r_[np.full(30, 0.8), np.full(15, 1.4)])
    nc = tmp_path / "radii.nc"
    xr.Dataset({"radius": ("particle", np.r_[np.full(30, 0.8), np.full(15, 1.4)])}).to_netcdf(nc)
    for src in (["--radii", txt], ["--radii", nc], ["--bidisperse", 1.75, 0.5, "--n", 45]):
        out = tmp_path / "r.nc"
        assert simulate(*src, "--phi", 0.4, "--strain", 0, "--no-progress", "-o", out) == 0
        with xr.open_dataset(out) as ds:
            assert ds.sizes["particle"] == 45 and list(ds.pair.values) == ["ss", "ls", "ll"]
            assert np.isfinite(ds.eta_r[0])
            if src[0] == "--bidisperse":
                assert ds.attrs["delta"] == 1.75 and ds.attrs["zeta"] == 0.5
                np.testing.assert_allclose(ds.radius.mean(), 1.0)


@pytest.mark.parametrize("args, message", [
    (["--phi", 0.5, "--n", 10, "--strain", 1], "exactly one of"),
    (["--mono", "--bidisperse", 2, 0.5, "--phi", 0.5, "--n", 10, "--strain", 1], "exactly one of"),
    (["--mono", "--phi", 0.8, "--n", 10, "--strain", 1], "phi"),
    (["--mono", "--n", 10, "--strain", 1], "--phi is required"),
    (["--mono", "--phi", 0.5, "--strain", 1], "--n is required"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", -1], "strain"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--transient", 1], "transient"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--mu", -1], "mu"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--threads", 999], "threads"),
    (["--bidisperse", 0.5, 0.5, "--phi", 0.5, "--n", 10, "--strain", 1], "delta"),
    (["--bidisperse", 2, 1.5, "--phi", 0.5, "--n", 10, "--strain", 1], "zeta"),
    (["--mono", "--phi", 0.5, "--n", 1, "--strain", 1], "--n"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--sample-interval", 0], "sample-interval"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--sample-interval", 0.3], "multiple"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--snapshots", -1], "snapshots"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--checkpoint-every", 0], "checkpoint"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--kn", -5], "kn"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--solver-tol", 0], "solver_tol"),
    (["--radii", "/nonexistent/r.txt", "--phi", 0.5, "--strain", 1], "does not exist"),
    (["--init-config", "/nonexistent/c.dat", "--strain", 0], "does not exist"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--target-error", 0.05],
     "needs --max-strain"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--max-strain", 3], "--target-error"),
    (["--mono", "--phi", 0.5, "--n", 10, "--strain", 1, "--target-error", 5,
      "--max-strain", 3], "--target-error"),
])
def test_bad_options_give_one_line(tmp_path, capsys, args, message):
    out = tmp_path / "r.nc"
    assert simulate(*args, "-o", out) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("polysusp: error:") and message in err[-1]
    assert "Traceback" not in "\n".join(err)
    assert not out.exists()


def test_target_error_run(tmp_path, capsys):
    """A reachable target ends the run at the first check after --strain."""
    out = tmp_path / "r.nc"
    assert simulate("--mono", "--n", 30, "--phi", 0.4, "--strain", 2.1, "--transient", 0.1,
                    "--target-error", 0.9, "--max-strain", 2.6, "--no-progress", "-o", out) == 0
    assert "stopped at strain 2.1 (target_error)" in capsys.readouterr().err
    with xr.open_dataset(out) as ds:
        assert ds.attrs["stop_reason"] == "target_error" and ds.sizes["time"] == 211
        assert ds.attrs["eta_r_error_dof"] >= 1
        assert 0 < ds.attrs["eta_r_rel_error"] <= 0.9


def test_unwritable_output_fails_before_running(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    assert simulate("--mono", "--n", 10, "--phi", 0.3, "--strain", 1, "--transient", 0.5,
                    "-o", blocker / "sub" / "r.nc") == 2
    assert "cannot write to" in capsys.readouterr().err


def test_bad_radius_files(tmp_path, capsys):
    bad = tmp_path / "bad.txt"
    bad.write_text("1.0\n-0.5\n1.2\n")
    nc = tmp_path / "novar.nc"
    xr.Dataset({"r": ("particle", np.ones(5))}).to_netcdf(nc)
    for path, message in ((bad, "positive"), (nc, "no variable 'radius'")):
        assert simulate("--radii", path, "--phi", 0.4, "--strain", 0, "-o", tmp_path / "o.nc") == 2
        assert message in capsys.readouterr().err
    assert simulate("--radii", bad.with_name("x.txt"), "--phi", 0.4, "--strain", 0,
                    "-o", tmp_path / "o.nc") == 2
    good = tmp_path / "good.txt"
    np.savetxt(good, np.ones(6))
    assert simulate("--radii", good, "--n", 7, "--phi", 0.4, "--strain", 0,
                    "-o", tmp_path / "o.nc") == 2
    assert "disagrees" in capsys.readouterr().err
    assert not (tmp_path / "o.nc").exists()


def test_simulation_error_exit_3_without_result(tmp_path, capsys):
    out = tmp_path / "r.nc"
    code = simulate("--mono", "--n", 50, "--phi", 0.55, "--strain", 0.5, "--kn", 2, "--mu", 0,
                    "--no-progress", "-o", out)
    assert code == 3
    err = capsys.readouterr().err
    assert "simulation failed" in err and "overlap of particles" in err and "no run file" in err
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def _cli(*args):
    exe = shutil.which("polysusp")
    prog = [exe] if exe else [sys.executable, "-m", "polysusp.cli"]
    return [*prog, "simulate"], list(map(str, args))


def test_sigkill_and_resume_real_engine(tmp_path):
    """Kill a real run with SIGKILL after a checkpoint, resume: bitwise-equal time series."""
    common = ["--bidisperse", 1.4, 0.5, "--n", 60, "--phi", 0.55, "--strain", 2.0,
              "--transient", 0.2, "--seed", 7, "--no-progress", "--checkpoint-every", 0.2]
    prog, args = _cli(*common)
    ref = tmp_path / "ref.nc"
    res = subprocess.run(prog + args + ["-o", str(ref)], timeout=300, capture_output=True,
                         text=True, check=False)
    assert res.returncode == 0, res.stderr
    out, ckpt = tmp_path / "r.nc", tmp_path / "r.nc.ckpt"
    proc = subprocess.Popen(prog + args + ["-o", str(out), "--resume"],
                            stderr=subprocess.DEVNULL)
    t0 = time.monotonic()
    while not ckpt.exists() and proc.poll() is None and time.monotonic() - t0 < 120:
        time.sleep(0.02)
    time.sleep(np.random.default_rng().uniform(0.0, 0.3))
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    if out.exists():
        pytest.skip("the run finished before it could be killed (machine too fast)")
    assert ckpt.exists()
    res = subprocess.run(prog + args + ["-o", str(out), "--resume"], check=True, timeout=300,
                         capture_output=True, text=True)
    assert "resuming from" in res.stderr
    with xr.open_dataset(ref) as r, xr.open_dataset(out) as o:
        for name in r.data_vars:
            np.testing.assert_array_equal(r[name].values, o[name].values, err_msg=name)
        assert r.attrs["n_steps_total"] == o.attrs["n_steps_total"]
        assert r.attrs["n_attempts"] == 1 and o.attrs["n_attempts"] == 2
    assert not ckpt.exists()


def test_sigterm_writes_checkpoint(tmp_path):
    """A wall-time kill (SIGTERM) saves a checkpoint before the process ends."""
    prog, args = _cli("--mono", "--n", 30, "--phi", 0.5, "--strain", 2, "--transient", 1,
                      "-o", tmp_path / "r.nc")
    proc = subprocess.Popen(prog + args, stderr=subprocess.PIPE, text=True)
    for line in proc.stderr:  # progress lines (not a TTY): the run loop is going
        if "%" in line:
            break
    proc.send_signal(signal.SIGTERM)
    err = proc.stderr.read()
    proc.wait(timeout=120)
    assert proc.returncode == 130 and "checkpoint written" in err
    assert (tmp_path / "r.nc.ckpt").exists() and not (tmp_path / "r.nc").exists()


def test_same_command_same_run_file(tmp_path):
    """Issue 7: the same options and seed give identical run files (separate processes), but
    for what each run cost (polysusp.sim.output.TIMING_ATTRS) and a commit in between."""
    from polysusp.sim.output import without_timing

    prog, args = _cli("--bidisperse", 2, 0.65, "--n", 60, "--phi", 0.5, "--strain", 0.02,
                      "--seed", 2, "--snapshots", 1, "--no-progress")
    files = []
    for name in ("a.nc", "b.nc"):
        subprocess.run(prog + args + ["-o", str(tmp_path / name)], check=True, timeout=300,
                       capture_output=True)
        files.append(tmp_path / name)
    with xr.open_dataset(files[0]) as a, xr.open_dataset(files[1]) as b:
        for ds in (a, b):
            assert ds.attrs["n_attempts"] == 1
            assert 0 < ds.attrs["cpu_seconds"] <= ds.attrs["wall_seconds"] * os.cpu_count() + 0.1
        a, b = without_timing(a), without_timing(b)
        a.attrs.pop("git_commit")  # another engineer may commit between the two runs
        b.attrs.pop("git_commit")
        assert a.identical(b)


def _mutations():
    """Malformed variants of the 11.4 configuration file (text in, text out)."""
    from hypothesis import strategies as st

    lines = STATIC.read_text().splitlines()

    @st.composite
    def mutate(draw):
        out = list(lines)
        kind = draw(st.sampled_from(["drop", "dup", "token", "truncate", "header", "overlap",
                                     "blank-header", "binary"]))
        i = draw(st.integers(2, len(out) - 1))
        if kind == "drop":
            del out[i]
        elif kind == "dup":
            out.insert(i, out[i])
        elif kind == "token":
            toks = out[i].split()
            j = draw(st.integers(0, len(toks) - 1))
            toks[j] = draw(st.sampled_from(["nan", "-1", "0", "x", "1e400", "", "1,5", "inf"]))
            out[i] = " ".join(toks)
        elif kind == "truncate":
            text = "\n".join(out)
            return text[: draw(st.integers(0, len(text) - 1))]
        elif kind == "header":
            toks = out[1].split()
            j = draw(st.integers(1, len(toks) - 1))
            toks[j] = draw(st.sampled_from(["-3", "0", "0.9", "abc", "1e9", "2.5"]))
            out[1] = " ".join(toks)
        elif kind == "overlap":
            out[3] = " ".join(out[2].split()[:3] + ["1"])
        elif kind == "blank-header":
            out = out[2:]
        else:
            return "\x00\xff" * 50
        return "\n".join(out) + "\n"

    return mutate()


def test_fuzz_malformed_lfdem_files(tmp_path_factory, capsys):
    """Issue 7: malformed configuration files give one clean error line, never a traceback."""
    from hypothesis import HealthCheck, given, settings


    @settings(max_examples=40, deadline=None, derandomize=True,
              suppress_health_check=[HealthCheck.function_scoped_fixture])
    @given(text=_mutations())
    def check(text):
        d = tmp_path_factory.mktemp("fuzz")
        conf, out = d / "c.dat", d / "r.nc"
        conf.write_bytes(text.encode("utf-8", "surrogateescape"))
        capsys.readouterr()
        code = simulate("--init-config", conf, "--strain", 0, "--mu", 0, "--no-progress",
                        "-o", out)
        err = capsys.readouterr().err
        assert "Traceback" not in err
        if code != 0:
            assert code == 2 and err.strip().splitlines()[-1].startswith("polysusp: error:")
            assert not out.exists()
        else:
            assert out.exists()

    check()
