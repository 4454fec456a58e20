"""What users pay for precision at phi = 0.6: a baseline revision against the working tree.

Usage:
    python benchmarks/bench_precision.py [--baseline 8325d2a] [--cases mono500,bi3_500,logn1000]
        [--transient 0.5] [--measure 0.5] [--rounds 1] [--workdir DIR] [--keep]
        [--new-args "--springs implicit --solver dilu --disp-max 0.002"]
        [--check-target mono500 --check-max-strain 14]

For every case, one initial configuration is made (``sim.initial.random_configuration`` of the
working tree, its CPU cost reported) and written in LF_DEM format; then the baseline and the
working tree run ``polysusp simulate --init-config`` on it alternately (round by round, so
that load drift on a shared machine hits both alike), each in a child process
(``_precision_child.py``) with the command line's production defaults: the stiffness rule
(initial_stiffness + tuning during the transient), the solver tolerances, sample interval
0.01. The baseline is ``git archive``d into a temporary directory and selected by PYTHONPATH.

Reported per case and revision, after ``--transient`` (all CPU = process time of the child,
numba cache warm): CPU s per strain, steps per strain and the share of steps whose dt was set
by the sliding-speed cap / the largest non-affine speed / disp_max itself / a sample strain;
CG iterations per solve; solve CPU per CG iteration [us] (assembly and block inverses
included); the integrated correlation time tau of eta_r [strain] and its relative fluctuation
sigma/mean; the strain T_5 = 2 tau (sigma/mean)^2 / 0.05^2 after which the standard error of
the mean is 5 %; and the CPU to get there, C_5 = C_transient + CPU/strain * T_5, where
C_transient is the CPU per strain of the measured transient times the CLI's default transient
(2 strain). tau and sigma/mean are pooled over both revisions (the physics is the same; the
pooled value is less noisy), so the C_5 ratio is the ratio users pay for one precision.

``--check-target CASE`` then checks the estimate once: the working tree runs that case from
the same start with the CLI's defaults and ``--strain 6 --target-error 0.05 --max-strain
S`` (transient 2, then at least four 1-strain blocks), and the strain and CPU it took to stop
are printed beside the estimate (T_5 + 2, C_5).

Caveat (docs/simulator.md, "Precision-targeted runs"): at phi = 0.6 the fluctuations that
set the precision are about a strain long, so the tau and sigma of a window that fits this
script's budget underestimate T_5 by up to two orders of magnitude (mono500: T_5 = 0.55 from
strain 0.4-0.8, about 78 from a 3.8-strain run). C_5 is then a lower bound. The C_5 ratio
equals the CPU-per-strain ratio when the physics and the transient are the same.

Cases: mono500 (N = 500), bi3_500 (delta = 3, zeta = 0.65, N = 500), logn1000 (log-normal
alpha = 0.3, N = 1000, radii from ``polysusp psd sample``), all at phi = 0.6.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from polysusp.sim.output import machine_attrs

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
CLI_TRANSIENT = 2.0  # polysusp.sim.cli.DEFAULT_TRANSIENT (strain)
TARGET = 0.05

CASES = {  # name: (radius options for `polysusp simulate` or "psd", N, phi)
    "mono500": (["--mono"], 500, 0.6),
    "bi3_500": (["--bidisperse", "3", "0.65"], 500, 0.6),
    "logn1000": ("psd", 1000, 0.6),
    "smoke": (["--mono"], 60, 0.45),  # seconds: to test the script itself
    "lfdem_start": (["--bidisperse", "2", "0.65"], 500, 0.58),  # bench_start.py's start
}


def baseline_tree(rev: str, dest: Path) -> Path:
    """Extract ``src/`` of revision ``rev`` into ``dest``; return the PYTHONPATH entry."""
    dest.mkdir(parents=True, exist_ok=True)
    arch = subprocess.run(["git", "-C", str(REPO), "archive", rev, "src"], check=True,
                          capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(dest)], input=arch, check=True)
    return dest / "src"


#: ``polysusp`` of the revision on PYTHONPATH (the console script would run the installed one)
POLYSUSP = [sys.executable, "-c", "import sys; from polysusp.cli import main; sys.exit(main())"]


def revision_env(pythonpath: Path) -> dict:
    """Environment of a child process that runs the revision whose ``src`` is ``pythonpath``,
    on one thread."""
    return dict(os.environ, PYTHONPATH=str(pythonpath), NUMBA_NUM_THREADS="1",
                OMP_NUM_THREADS="1")


def child_cpu(cmd, env) -> float:
    """Run ``cmd``; return its CPU time (user + system, from wait4)."""
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, ru = os.wait4(proc.pid, 0)
    err = proc.stderr.read().decode()
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} failed ({proc.returncode}):\n{err[-2000:]}")
    return ru.ru_utime + ru.ru_stime


def make_start(name: str, work: Path, env) -> tuple[Path, float]:
    """Initial configuration of a case (LF_DEM file) and the CPU it took."""
    opts, n, phi = CASES[name]
    conf = work / f"{name}.conf"
    radii = []
    cpu = 0.0
    if opts == "psd":
        rad = work / f"{name}_radii.nc"
        cpu += child_cpu([*POLYSUSP, "psd", "sample", "--family", "lognormal", "--alpha",
                          "0.3", "--n", str(n), "-o", str(rad)], env)
        radii = ["--radii", str(rad)]
    code = (
        "import sys, numpy as np\n"
        "from polysusp.sim import cli\n"
        "from polysusp.cli import build_parser\n"
        "from polysusp.sim.initial import random_configuration\n"
        "from polysusp.sim.io import write_lfdem_config\n"
        "args = build_parser().parse_args(['simulate', '--strain', '0', '-o', 'x.nc'] + sys.argv[2:])\n"
        "a, phi, meta = cli._radius_set(args)\n"
        "x, box = random_configuration(a, phi, 1)\n"
        "write_lfdem_config(sys.argv[1], x, a, box, phi)\n"
    )
    extra = radii if radii else [*opts, "--n", str(n)]
    cpu += child_cpu([sys.executable, "-c", code, str(conf), *extra, "--phi", str(phi)], env)
    return conf, cpu


def run_child(conf: Path, pythonpath: Path, transient: float, measure: float, out: Path,
              extra: tuple[str, ...] = ()) -> dict:
    env = revision_env(pythonpath)
    strain = round(transient + measure, 2)
    cmd = [sys.executable, str(HERE / "_precision_child.py"), str(out.with_suffix(".json")), "--",
           "--init-config", str(conf), "--strain", f"{strain:g}", "--transient", f"{transient:g}",
           "--no-progress", "-o", str(out), *extra]
    cpu = child_cpu(cmd, env)
    rec = json.loads(out.with_suffix(".json").read_text())
    rec["cpu_process"] = cpu
    return rec


def run_to_target(conf: Path, pythonpath: Path, out: Path, max_strain: float,
                  extra: tuple[str, ...] = ()) -> dict:
    """A run taken to the 5 % target (CLI defaults otherwise): its CPU, strain, stop reason
    and achieved error."""
    import xarray as xr

    env = revision_env(pythonpath)
    least = CLI_TRANSIENT + 4.0
    cmd = [*POLYSUSP, "simulate", "--init-config", str(conf), "--strain", f"{least:g}", "--target-error",
           f"{TARGET:g}", "--max-strain", f"{max(max_strain, least):g}", "--no-progress",
           "-o", str(out), *extra]
    cpu = child_cpu(cmd, env)
    with xr.open_dataset(out) as ds:
        return {"cpu": cpu, "run_strain": float(ds.attrs["run_strain"]),
                "stop_reason": str(ds.attrs["stop_reason"]),
                "eta_r_rel_error": float(ds.attrs["eta_r_rel_error"])}


def warm_cache(pythonpath: Path, work: Path) -> None:
    """One tiny run so that numba compiles (or loads its cache) before anything is timed."""
    child_cpu([*POLYSUSP, "simulate", "--mono", "--n", "20", "--phi", "0.3", "--strain", "0.02",
               "--no-progress", "-o", str(work / "warm.nc")], revision_env(pythonpath))


def tau_int(x: np.ndarray, dt: float) -> float:
    """Integrated autocorrelation time [strain] with Sokal's self-consistent window (c = 5)."""
    x = np.asarray(x, dtype=float) - np.mean(x)
    n = x.size
    if n < 8 or not np.any(x):
        return math.nan
    f = np.fft.rfft(x, 2 * n)
    acf = np.fft.irfft(f * np.conj(f))[:n]
    acf /= acf[0]
    tau = 0.5
    for w in range(1, n):
        tau += acf[w]
        if w >= 5 * tau:
            break
    return max(tau, 0.5) * dt


def analyse(rec: dict, transient: float) -> dict:
    s = np.array(rec["strain"]) - rec["strain"][0]
    cpu = np.array(rec["cpu"])
    k0 = int(np.searchsorted(s, transient - 1e-9))
    k1 = len(s) - 1
    ds = s[k1] - s[k0]

    def d(key):
        v = np.array(rec[key], dtype=float)
        return v[k1] - v[k0]

    steps = d("n_steps")
    lim = {k: d("lim_" + k) / steps for k in ("slide", "vel", "cap", "sample")}
    eta = np.array(rec["eta_r"])[k0:]
    return {
        "cpu_per_strain": (cpu[k1] - cpu[k0]) / ds,
        "cpu_per_strain_transient": (cpu[k0] - cpu[0]) / max(s[k0] - s[0], 1e-12),
        "steps_per_strain": steps / ds,
        "limit": lim,
        "iters_per_solve": d("iters") / d("solves"),
        "us_per_iter": 1e6 * d("solve_cpu") / d("iters"),
        "solve_share": d("solve_cpu") / (cpu[k1] - cpu[k0]),
        "eta_mean": float(np.mean(eta)), "eta_rel_sigma": float(np.std(eta) / np.mean(eta)),
        "tau": tau_int(eta, float(np.median(np.diff(s)))),
        "kn": rec["kn"][-1], "max_overlap": float(np.mean(np.array(rec["max_overlap"])[k0:])),
        "eta": eta.tolist(),
    }


def cost_to_target(a: dict, tau: float, rel_sigma: float) -> tuple[float, float]:
    """(strain T_5 after the transient, CPU to reach it including the CLI transient)."""
    t5 = 2.0 * tau * (rel_sigma / TARGET) ** 2
    return t5, a["cpu_per_strain_transient"] * CLI_TRANSIENT + a["cpu_per_strain"] * t5


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", default="8325d2a", help="git revision to compare against")
    ap.add_argument("--cases", default="mono500,bi3_500,logn1000")
    ap.add_argument("--transient", type=float, default=0.5, help="strain before measuring")
    ap.add_argument("--measure", type=float, default=0.5, help="strain measured")
    ap.add_argument("--rounds", type=int, default=1, help="baseline/new alternations per case")
    ap.add_argument("--workdir", help="keep inputs and run files here (default: a temp dir)")
    ap.add_argument("--json", help="write all numbers to this file")
    ap.add_argument("--new-args", default="",
                    help="extra `polysusp simulate` options for the working tree's runs only, "
                         "e.g. \"--springs implicit --solver dilu --disp-max 0.002\"")
    ap.add_argument("--starts", help="directory with <case>.conf LF_DEM start files to use "
                                     "instead of new random configurations (saves their cost)")
    ap.add_argument("--check-target", metavar="CASE",
                    help="afterwards take the working tree's run of CASE (one of --cases) to "
                         "the 5 %% target and compare with the estimate")
    ap.add_argument("--check-max-strain", type=float, default=14.0,
                    help="strain cap of that run (%(default)s)")
    args = ap.parse_args()
    cases = args.cases.split(",")
    bad = [c for c in cases if c not in CASES]
    if bad:
        sys.exit(f"bench_precision: unknown case(s) {bad}; choose from {list(CASES)}")
    if args.check_target and args.check_target not in cases:
        sys.exit(f"bench_precision: --check-target {args.check_target} is not in --cases")
    work = Path(args.workdir) if args.workdir else Path(tempfile.mkdtemp(prefix="bench_prec_"))
    work.mkdir(parents=True, exist_ok=True)
    new_src = REPO / "src"
    base_src = baseline_tree(args.baseline, work / "baseline")
    head = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"],
                          capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "src"],
                           capture_output=True, text=True).stdout.strip()
    print(f"CPU: {machine_attrs()['cpu_model']}, {os.cpu_count()} logical cores; load {os.getloadavg()[0]:.1f}")
    print(f"baseline {args.baseline} vs working tree {head}{' (modified)' if dirty else ''}; "
          f"transient {args.transient}, measured {args.measure} strain, {args.rounds} round(s)"
          + (f"; working tree with {args.new_args}" if args.new_args else ""))
    for src in (base_src, new_src):
        warm_cache(src, work)
    env_new = revision_env(new_src)
    new_args = tuple(shlex.split(args.new_args))
    results = {}
    for name in cases:
        given = Path(args.starts) / f"{name}.conf" if args.starts else None
        if given is not None and given.is_file():
            conf, cpu_start = given, math.nan
            print(f"\n{name}: initial configuration given ({given})", flush=True)
        else:
            conf, cpu_start = make_start(name, work, env_new)
            print(f"\n{name}: initial configuration {cpu_start:.0f} CPU s (not in C_5)",
                  flush=True)
        runs = {"base": [], "new": []}
        for r in range(args.rounds):
            for tag, src in (("base", base_src), ("new", new_src)):
                rec = run_child(conf, src, args.transient, args.measure,
                                work / f"{name}_{tag}_{r}.nc",
                                new_args if tag == "new" else ())
                a = analyse(rec, args.transient)
                runs[tag].append(a)
                print(f"  {tag} round {r}: {a['cpu_per_strain']:.0f} CPU s/strain, "
                      f"{a['steps_per_strain']:.0f} steps/strain, {a['iters_per_solve']:.1f} it/solve, "
                      f"{a['us_per_iter']:.0f} us/it, eta_r {a['eta_mean']:.0f}, kn {a['kn']:.3g} "
                      f"(load {os.getloadavg()[0]:.1f})", flush=True)
        pooled = np.concatenate([(np.array(a["eta"]) / a["eta_mean"]) for t in runs
                                 for a in runs[t]])
        rel_sigma = float(np.std(pooled))
        tau = float(np.nanmean([a["tau"] for t in runs for a in runs[t]]))
        summary = {}
        for tag in runs:
            m = {k: float(np.mean([a[k] for a in runs[tag]]))
                 for k in ("cpu_per_strain", "cpu_per_strain_transient", "steps_per_strain",
                           "iters_per_solve", "us_per_iter", "solve_share", "eta_mean",
                           "max_overlap", "kn")}
            m["limit"] = {k: float(np.mean([a["limit"][k] for a in runs[tag]]))
                          for k in runs[tag][0]["limit"]}
            m["tau_own"] = float(np.nanmean([a["tau"] for a in runs[tag]]))
            m["t5"], m["cpu5"] = cost_to_target(m, tau, rel_sigma)
            summary[tag] = m
        summary.update(tau=tau, rel_sigma=rel_sigma, cpu_start=cpu_start,
                       ratio_cpu_per_strain=summary["new"]["cpu_per_strain"]
                       / summary["base"]["cpu_per_strain"],
                       ratio_cpu5=summary["new"]["cpu5"] / summary["base"]["cpu5"])
        results[name] = {"summary": summary,
                         "runs": {t: [{k: v for k, v in a.items() if k != "eta"} for a in runs[t]]
                                  for t in runs}}
        print(f"  {'':6}{'CPU/strain':>11}{'steps/strain':>13}{'slide/vel/cap/smp %':>22}"
              f"{'it/solve':>9}{'us/it':>7}{'tau':>7}{'T_5':>7}{'CPU_5 [s]':>11}")
        for tag in ("base", "new"):
            m = summary[tag]
            lim = "/".join(f"{100 * m['limit'][k]:.0f}" for k in ("slide", "vel", "cap", "sample"))
            print(f"  {tag:6}{m['cpu_per_strain']:11.0f}{m['steps_per_strain']:13.0f}{lim:>22}"
                  f"{m['iters_per_solve']:9.1f}{m['us_per_iter']:7.0f}{m['tau_own']:7.3f}"
                  f"{m['t5']:7.1f}{m['cpu5']:11.0f}")
        print(f"  pooled tau {tau:.3f} strain, sigma/mean {rel_sigma:.3f}; ratio new/base: "
              f"CPU per strain {summary['ratio_cpu_per_strain']:.3f}, "
              f"CPU to 5 % {summary['ratio_cpu5']:.3f}", flush=True)
        if name == args.check_target:
            chk = run_to_target(conf, new_src, work / f"{name}_target.nc",
                                args.check_max_strain, new_args)
            est = summary["new"]
            results[name]["check_target"] = chk
            print(f"  taken to the target: stopped at strain {chk['run_strain']:g} "
                  f"({chk['stop_reason']}, eta_r error {100 * chk['eta_r_rel_error']:.1f} %) "
                  f"after {chk['cpu']:.0f} CPU s; estimated: strain "
                  f"{CLI_TRANSIENT + est['t5']:.1f}, {est['cpu5']:.0f} CPU s", flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    if not args.workdir:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
