"""Standard-error estimators of a time average on AR(1) series with known truth.

Compares, at run lengths n / (2 tau) from 1 to 90 independent samples (tau the integrated
autocorrelation time in samples), the project's estimator (:func:`polysusp.stats.time_average`)
with the field's tools: fixed batch means (4 blocks, the former estimator), Flyvbjerg-Petersen
reblocking with Jonsson's (2018) automatic block choice, and ``pymbar.timeseries``'
statistical inefficiency (Chodera 2016; skipped if pymbar is not installed). For each it
prints the median of err / exact standard error, the rms of the normal-equivalent z of the
true mean (1 for calibrated intervals) and the fraction beyond 2 (0.0455 expected), over runs
whose error it calls decidable (dof >= 1; the column ``dec``).

    python validation/estimators_ar1.py [--reps 400]
"""

from __future__ import annotations

import argparse
import math

import numpy as np
from scipy import stats as sst

from polysusp.stats import ar1_sem, ar1_series, time_average


def fixed_blocks(x, nb=4):
    m = np.array([p.mean() for p in np.array_split(x, nb)])
    return x.mean(), m.std(ddof=1) / math.sqrt(nb), nb - 1


def reblocking(x):
    """Flyvbjerg & Petersen (1989) blocking with Jonsson's (2018, PRE 98, 043304) test."""
    d = int(math.floor(math.log2(x.size)))
    y = np.asarray(x[: 2**d], float)
    s, gam = [], []
    while y.size >= 2:
        n = y.size
        mu = y.mean()
        s.append(np.var(y))
        gam.append(np.sum((y[:-1] - mu) * (y[1:] - mu)) / n)
        y = 0.5 * (y[0::2] + y[1::2])
    s, gam = np.array(s), np.array(gam)
    nk = 2.0 ** (d - np.arange(s.size))
    mstat = np.cumsum((nk * ((nk - 1) * s / nk**2 + gam) ** 2 / s**2)[::-1])[::-1]
    q = sst.chi2.ppf(0.99, np.arange(1, s.size + 1))
    k = next((i for i in range(s.size) if mstat[i] < q[i]), s.size - 1)
    return x.mean(), math.sqrt(s[k] / (nk[k] - 1)), max(nk[k] - 1, 1)


def ours(x):
    e = time_average(x, np.arange(x.size) * 0.01, 0.0)
    return e.mean, e.err, e.dof


def estimators():
    out = {"ours": ours, "fixed4": fixed_blocks, "reblock": reblocking}
    try:
        import pymbar.timeseries as pts

        def pymbar_g(x):
            g = pts.statistical_inefficiency(x)
            return x.mean(), x.std() * math.sqrt(g / x.size), x.size / g - 1
        out["pymbar"] = pymbar_g
    except ImportError:
        pass
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--reps", type=int, default=400)
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    est = estimators()
    print("tau   n  n/2tau | " + " | ".join(f"{k}: err/exact rms_z >2 dec" for k in est))
    for tau in (5.0, 17.0):
        rho = (2 * tau - 1) / (2 * tau + 1)
        for n in (41, 100, 300, 1000, 3000):
            exact = ar1_sem(1.0, rho, n)
            rows = {k: [] for k in est}
            for _ in range(args.reps):
                x = ar1_series(rng, n, rho)
                for k, f in est.items():
                    m, e, dof = f(x)
                    ok = dof >= 1 and math.isfinite(e)
                    z = float(sst.norm.ppf(np.clip(sst.t.cdf(m / e, dof), 1e-16, 1 - 1e-16))) \
                        if ok else math.nan
                    rows[k].append((e / exact, z, ok))
            cells = []
            for k, r in rows.items():
                r = np.array(r, float)
                z = r[r[:, 2] > 0, 1]
                cells.append(f"{np.median(r[:, 0]):.2f} "
                             + (f"{math.sqrt(np.mean(z**2)):.2f} {np.mean(np.abs(z) > 2):.3f}"
                                if z.size else "  -    -  ")
                             + f" {np.mean(r[:, 2]):.2f}")
            print(f"{tau:3.0f} {n:5d} {n / 2 / tau:6.1f} | " + " | ".join(cells), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
