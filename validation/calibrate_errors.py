"""Calibration of the standard error of time averages against the scatter of seeds.

Runs K seeds of one case at a tier's settings (``polysusp simulate``, skipping run files that
exist), then, for each run, compares its own error estimate with its distance from the mean
of the other K - 1 seeds:

    z_k = (x_k - mean_{j != k} x_j) / sqrt(err_k^2 + var_{j != k}/(K - 1))

where var_{j != k} is the sample variance of the other seeds' means (their own scatter, so a
z does not lean on the estimate it tests). A calibrated error gives rms z ~ 1 and |z| > 2 in
about 5 % of runs (more for few blocks: the z is then Student-t distributed). It also prints
the seed scatter over the median error and, for points of M seeds, the same test between
groups of M seeds (the error of a point with several seeds is their standard error of the
mean, :func:`polysusp.stats.seed_mean`).

    python validation/calibrate_errors.py run --case mono --phi 0.6 --n 200 --strain 4 \
        --transient 1 --seeds 12 --out results/calibration/default_mono
    python validation/calibrate_errors.py report results/calibration/default_mono

Settings of the tiers: smoke ``--n 50 --strain 0.5 --transient 0.1``; default ``--n 200
--strain 4 --transient 1``. The documented numbers are in docs/measurements.md.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import itertools
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import xarray as xr
from scipy import stats as sst

from polysusp.stats import MIN_INDEPENDENT, MIN_SEEDS, seed_mean, time_average, welch_dof


def _case_args(case: str) -> list[str]:
    """``polysusp simulate`` radius options of ``mono`` or ``bi:DELTA:ZETA``."""
    if case == "mono":
        return ["--mono"]
    if case.startswith("bi:"):
        _, delta, zeta = case.split(":")
        return ["--bidisperse", delta, zeta]
    raise SystemExit(f"calibrate_errors: case must be mono or bi:DELTA:ZETA (got {case!r})")


def run(args) -> int:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    todo = []
    for seed in range(1, args.seeds + 1):
        path = out / f"seed{seed:03d}.nc"
        if path.exists():
            continue
        cmd = [shutil.which("polysusp") or "polysusp", "simulate", *_case_args(args.case),
               "--n", str(args.n), "--phi", str(args.phi), "--strain", str(args.strain),
               "--transient", str(args.transient), "--seed", str(seed), "--no-progress",
               "--snapshots", "1", "-o", str(path), *args.extra]
        todo.append(cmd)
    print(f"calibrate_errors: {len(todo)} runs to do in {out}", file=sys.stderr)
    with cf.ThreadPoolExecutor(args.jobs) as pool:
        for rc in pool.map(lambda c: subprocess.run(c).returncode, todo):
            if rc:
                print(f"calibrate_errors: a run failed with status {rc}", file=sys.stderr)
    return 0


def _normal_z(z: float, dof: float) -> float:
    """The normal deviate with the same tail probability as Student's ``z`` at ``dof``."""
    if math.isinf(dof):
        return z
    return float(sst.norm.ppf(np.clip(sst.t.cdf(z, dof), 1e-16, 1 - 1e-16)))


def run_estimates(folder: Path, quantity: str) -> list:
    """Per-run estimates of ``quantity`` (after each run's own transient)."""
    out = []
    for path in sorted(folder.glob("seed*.nc")):
        with xr.open_dataset(path) as ds:
            out.append(time_average(ds[quantity].values, ds["strain"].values,
                                    float(ds.attrs["transient"])))
    return out


def z_scores(est: list) -> tuple[np.ndarray, np.ndarray]:
    """Each run against the mean of the others: (normal-equivalent z, decidable mask)."""
    z, ok = [], []
    for k, e in enumerate(est):
        rest = seed_mean(est[:k] + est[k + 1:])
        err = math.hypot(e.err, rest.err)
        dof = welch_dof([e.err, rest.err], [e.dof, rest.dof])
        z.append(_normal_z((e.mean - rest.mean) / err, dof) if dof >= 1 else math.nan)
        ok.append(dof >= 1)
    return np.array(z), np.array(ok)


def group_z(est: list, m: int, every: bool = False) -> np.ndarray:
    """Points of ``m`` seeds against the mean of all other seeds: disjoint consecutive
    groups, or ``every`` subset of m seeds (correlated z, but a steadier rms)."""
    z = []
    k = len(est)
    subsets = (itertools.combinations(range(k), m) if every
               else (range(g * m, (g + 1) * m) for g in range(k // m)))
    for idx in subsets:
        idx = set(idx)
        grp = [e for i, e in enumerate(est) if i in idx]
        rest = [e for i, e in enumerate(est) if i not in idx]
        if not rest:
            continue
        a, b = seed_mean(grp), seed_mean(rest)
        dof = welch_dof([a.err, b.err], [a.dof, b.dof])
        if dof >= 1:
            z.append(_normal_z((a.mean - b.mean) / math.hypot(a.err, b.err), dof))
    return np.array(z)


def report(args) -> int:
    for folder in map(Path, args.folders):
        est = run_estimates(folder, args.quantity)
        if len(est) < 4:
            raise SystemExit(f"calibrate_errors: {folder} has {len(est)} runs; need >= 4")
        means = np.array([e.mean for e in est])
        errs = np.array([e.err for e in est])
        z, ok = z_scores(est)
        zk = z[ok]
        taus = np.array([e.tau for e in est])
        nind = np.array([e.n_independent for e in est])
        print(f"{folder}: {len(est)} seeds, {args.quantity} mean {means.mean():.4g}, seed "
              f"scatter {means.std(ddof=1):.3g} = {means.std(ddof=1) / np.median(errs):.2f} x "
              f"median run error {np.median(errs):.3g}; tau median {np.median(taus):.3f} strain, "
              f"n/(2 tau) {np.median(nind):.1f} (range {nind.min():.1f}-{nind.max():.1f})")
        if zk.size:
            print(f"  single runs: {zk.size} of {len(est)} decidable; rms z {np.sqrt(np.mean(zk**2)):.2f}"
                  f" (sampling error ~{1 / math.sqrt(2 * zk.size):.2f}), |z| > 2 in "
                  f"{int(np.sum(np.abs(zk) > 2))} (expected {0.0455 * zk.size:.1f})")
        else:
            print(f"  single runs: none decidable (fewer than {MIN_INDEPENDENT:g} independent "
                  "samples per run): one run's error carries no verdict at these settings")
        for m in (MIN_SEEDS, 2 * MIN_SEEDS):
            zg = group_z(est, m)
            if zg.size >= 2:
                print(f"  points of {m} seeds: {zg.size} disjoint groups, rms z "
                      f"{np.sqrt(np.mean(zg**2)):.2f}, |z| > 2 in {int(np.sum(np.abs(zg) > 2))}, "
                      f"largest |z| {np.abs(zg).max():.2f}")
        za = group_z(est, MIN_SEEDS, every=True)
        if za.size:
            print(f"  every set of {MIN_SEEDS} seeds ({za.size}, correlated): rms z "
                  f"{np.sqrt(np.mean(za**2)):.2f}, |z| > 2 in {np.mean(np.abs(za) > 2):.1%} "
                  "(4.6 % expected)")
        if args.verbose:
            for k, e in enumerate(est):
                print(f"    seed {k + 1:3d}: {e.mean:10.4g} +- {e.err:8.3g} (dof {e.dof:5.1f}, tau "
                      f"{e.tau:.3f}) z {z[k]:+.2f}")
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="run K seeds of a case (existing run files are kept)")
    r.add_argument("--case", required=True, help="mono or bi:DELTA:ZETA")
    r.add_argument("--phi", type=float, required=True)
    r.add_argument("--n", type=int, required=True)
    r.add_argument("--strain", type=float, required=True)
    r.add_argument("--transient", type=float, required=True)
    r.add_argument("--seeds", type=int, required=True, help="seeds 1..K")
    r.add_argument("--jobs", type=int, default=1)
    r.add_argument("--out", required=True)
    r.add_argument("extra", nargs="*", help="further polysusp simulate options (after --)")
    r.set_defaults(func=run)
    q = sub.add_parser("report", help="calibration of the error estimate in run folders")
    q.add_argument("folders", nargs="+")
    q.add_argument("--quantity", default="eta_r", help="time series (eta_r, N1, N2, Pi)")
    q.add_argument("-v", "--verbose", action="store_true", help="one line per run")
    q.set_defaults(func=report)
    args = p.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    raise SystemExit(main())
