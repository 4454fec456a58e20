"""How many seeds per grid point the position of the viscosity minimum needs.

Reads the run files of one delta's zeta grid at one phi (``results/runs``), aggregates them
as the pipeline does (:func:`polysusp.analysis.aggregate.build_rheology`, points of the
bidisperse grid as the claim uses them, :func:`polysusp.analysis.select.zeta_curve`), and
projects the claim's interval onto more seeds:

- truth: a polynomial of ``--degree`` in zeta fitted to ln eta_r (weights 1 / error^2); its
  reduced chi^2 says whether it describes the points;
- a run's scatter: the point's relative error x sqrt(seeds) (the error of a point of three
  or more seeds is their standard error);
- for k seeds at the inner points (the grid's ends keep theirs), ``--draws`` curves are
  drawn around the truth (Student t with k - 1 degrees of freedom, the point's scatter /
  sqrt(k)) and :func:`polysusp.analysis.claims.vertices` placed on each: the central
  95.45 % of those vertices is the interval a measurement at k seeds would have, and the
  claim's criterion (:func:`polysusp.analysis.claims.delta_claims`) gives the verdict such an
  interval centred on the truth would get;
- CPU: k x inner points x the grid's mean CPU seconds per run (``cpu_seconds`` of the
  aggregated runs).

An assumption, not a measurement: a truth the points scatter about by more than their
errors (reduced chi^2 well above 1) or a different shape between the points moves the
answer; the measured interval at the seeds run is printed beside it.

    python validation/zeta_min_projection.py --runs results --delta 2 --seeds 12 24 48
"""

from __future__ import annotations

import argparse
import glob
import math
from pathlib import Path

import numpy as np

from polysusp.analysis import claims, select
from polysusp.analysis.aggregate import build_rheology
from polysusp.stats import LEVEL


def grid_files(runs: Path, delta: float, phi: float) -> list[str]:
    """Run files of the bidisperse cases of ``delta`` at ``phi`` (every N of the grid)."""
    files = sorted(glob.glob(str(runs / f"runs/case~bi_d{delta:g}_z*/phi~{phi:.2f}/seed~*.nc")))
    if not files:
        raise SystemExit(f"error: no run files of delta {delta:g} at phi {phi:.2f} under {runs}")
    return files


def project(z, value, err, n_seeds, inner, seeds, degree=3, draws=4000, seed=0):
    """(truth vertex, reduced chi^2, [(k, lo, hi)]) of the projection (module docstring)."""
    y, s = np.log(value), err / value
    coef = np.polyfit(z, y, degree, w=1.0 / s)
    truth = np.polyval(coef, z)
    chi2 = float(np.sum(((y - truth) / s) ** 2) / max(z.size - degree - 1, 1))
    fine = np.linspace(z[0], z[-1], 20001)
    vertex = float(fine[np.argmin(np.polyval(coef, fine))])
    per_run = s * np.sqrt(n_seeds)
    rng = np.random.default_rng(seed)
    out = []
    for k in seeds:
        n = np.where(inner, k, n_seeds)
        noise = rng.standard_t(np.maximum(n - 1, 1), size=(draws, z.size))
        v = claims.vertices(z, truth + per_run / np.sqrt(n) * noise)
        lo, hi = np.quantile(v, [0.5 - LEVEL / 2, 0.5 + LEVEL / 2])
        out.append((int(k), float(lo), float(hi)))
    return vertex, chi2, out


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=Path, default=Path("results"), help="the tier's results/")
    ap.add_argument("--delta", type=float, required=True)
    ap.add_argument("--phi", type=float, default=0.60)
    ap.add_argument("--seeds", type=int, nargs="+", default=[12, 24, 48])
    ap.add_argument("--inner", type=float, nargs=2, default=[0.45, 0.75],
                    help="zeta range whose points get the projected seeds (the grid's ends keep theirs)")
    ap.add_argument("--degree", type=int, default=3)
    ap.add_argument("--draws", type=int, default=4000)
    a = ap.parse_args(argv)

    files = grid_files(a.runs, a.delta, a.phi)
    rheo = build_rheology(files, tier="projection")
    c = select.zeta_curve(rheo, a.delta, a.phi, with_mono=False)
    n_seeds = np.array([float(rheo["n_seeds"].sel(case=k, phi=a.phi)) for k in c["case"]])
    if c["zeta"].size < a.degree + 2:
        raise SystemExit(f"error: {c['zeta'].size} grid points, too few for degree {a.degree}")
    inner = (c["zeta"] >= a.inner[0] - 1e-9) & (c["zeta"] <= a.inner[1] + 1e-9)
    cpu = float(np.nanmean(rheo["cpu_seconds"].values))  # a run's, from its run file
    print(f"delta {a.delta:g}, phi {a.phi:.2f}: {len(files)} runs, {cpu:.0f} CPU s each on average")
    for zz, v, e, n in zip(c["zeta"], c["value"], c["err"], n_seeds):
        print(f"  zeta {zz:.2f}: eta_r {v:8.1f} +- {100 * e / v:4.1f} % ({n:.0f} seeds; "
              f"a run {100 * e / v * math.sqrt(n):4.1f} %)")
    best, err, dof, (lo, hi) = claims.zeta_min(c["zeta"], c["value"], c["err"], c["case"],
                                               dof=c["dof"])
    crit = claims.delta_claims([a.delta])[0].test
    print(f"measured: vertex {best:.3f}, interval [{lo:.3f}, {hi:.3f}]: "
          f"{crit.verdict(best, err, dof, (lo, hi))}")
    vertex, chi2, rows = project(c["zeta"], c["value"], c["err"], n_seeds, inner, a.seeds,
                                 a.degree, a.draws)
    print(f"truth: degree-{a.degree} polynomial in ln eta_r, vertex {vertex:.3f}, "
          f"reduced chi^2 {chi2:.2f}")
    for k, lo, hi in rows:
        core_h = k * int(inner.sum()) * cpu / 3600
        verdict = crit.verdict(vertex, (hi - lo) / 4, math.inf, (lo, hi))
        print(f"  {k:4d} seeds at the {int(inner.sum())} inner points: interval [{lo:.3f}, "
              f"{hi:.3f}] -> {verdict}; {core_h:.2f} core-hours for those points")


if __name__ == "__main__":
    main()
