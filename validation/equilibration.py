"""How much of a run's start must be discarded: the fixed transient against one chosen from the data.

For every run file given (``results/runs/case~*/phi~*/seed~*.nc`` of a finished tier) it
prints the strain at which the stiffness tuner last raised kn (``kn`` series; nothing before it
may be averaged, the model changes there), the start t0 that maximises the number of
independent samples of eta_r after it (Chodera 2016, J. Chem. Theory Comput. 12, 1799, the
rule of ``pymbar.timeseries.detect_equilibration``, with :func:`polysusp.stats.integrated_time`
and candidates every ``--step`` strain, keeping at least ``--keep`` strain), and the time
average of eta_r after the run's own transient and after max(t0, last kn change). The summary
gives the quantiles of that data-chosen start, the share of each run's strain it would spare
against the fixed transient, and the largest change of the averages.

Usage: python validation/equilibration.py RUN_FILE... [--phi-min 0.58] [--step 0.05] [--keep 1]
"""

from __future__ import annotations

import argparse

import numpy as np
import xarray as xr

from polysusp.stats import integrated_time


def detected_start(strain: np.ndarray, values: np.ndarray, step: float, keep: float) -> float:
    """The start t0 [strain] maximising n(t0) / g(t0), g = 2 tau the statistical inefficiency
    of the samples after t0, over candidates every ``step`` leaving at least ``keep``."""
    best, best_t0 = -1.0, 0.0
    for t0 in np.arange(0.0, strain[-1] - keep + 1e-9, step):
        x = values[strain >= t0 - 1e-9]
        n_eff = x.size / (2.0 * integrated_time(x))
        if n_eff > best:
            best, best_t0 = n_eff, float(t0)
    return best_t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--phi-min", type=float, default=0.58)
    ap.add_argument("--step", type=float, default=0.05)
    ap.add_argument("--keep", type=float, default=1.0)
    args = ap.parse_args()
    rows = []
    for path in args.runs:
        ds = xr.open_dataset(path)
        if float(ds.attrs["phi"]) < args.phi_min - 1e-9:
            continue
        s, eta, kn = (ds[v].values for v in ("strain", "eta_r", "kn"))
        fixed = float(ds.attrs["transient"])
        raised = np.flatnonzero(np.diff(kn) != 0)
        last_kn = float(s[raised[-1] + 1]) if raised.size else 0.0
        t0 = detected_start(s, eta, args.step, args.keep)
        start = max(t0, last_kn)
        m_fixed, m_data = eta[s >= fixed - 1e-9].mean(), eta[s >= start - 1e-9].mean()
        rows.append((path, float(ds.attrs["phi"]), last_kn, t0, fixed, float(s[-1]),
                     m_fixed, m_data))
        print(f"{path}: last kn change {last_kn:.2f}, t0 {t0:.2f}, fixed {fixed:g}; eta_r "
              f"{m_fixed:.1f} -> {m_data:.1f} ({100 * (m_data / m_fixed - 1):+.1f} %)")
    if not rows:
        raise SystemExit("equilibration: no run at phi >= --phi-min among the files given")
    a = np.array([r[2:] for r in rows])
    start = np.maximum(a[:, 0], a[:, 1])
    spared = (a[:, 2] - start) / a[:, 3]
    change = np.abs(a[:, 5] / a[:, 4] - 1)
    q = np.quantile(start, [0.25, 0.5, 0.75])
    print(f"{len(rows)} runs: data-chosen start quartiles {q[0]:.2f} {q[1]:.2f} {q[2]:.2f}, "
          f"largest {start.max():.2f} strain; last kn change up to {a[:, 0].max():.2f}; "
          f"strain spared against the fixed transient: median {100 * np.median(spared):.0f} %, "
          f"mean {100 * spared.mean():.0f} % of the run (negative: later than fixed); "
          f"|change of eta_r| median {100 * np.median(change):.1f} %, largest "
          f"{100 * change.max():.1f} %")


if __name__ == "__main__":
    main()
