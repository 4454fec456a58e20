"""Paired runs: the engine's defaults against LF_DEM's scheme (and a stiffer kn) from shared states.

Unpaired seeds cannot resolve a systematic difference of 1 % at phi = 0.6 (their scatter is
about 13 % at N = 250, 3 strains); paired runs can, because both schemes start from the same
sheared state and follow the same path until they decorrelate (about 0.6 strain).

For each case and seed a *mother run* is made with the production defaults (``ModelParams()``:
implicit springs, disp_max 2e-3 shrinking as 5e4 / kn above kn = 5e4, CG tolerance 1e-3 with
the warm-start reduction 0.03): a
random configuration, ``initial_stiffness(phi)`` raised during a ``--transient`` by the
production tuner (``StiffnessTuner``, max overlap 3 %), then kn fixed. Every ``--window``
strain after the transient its state is taken; the mother's own next window is the defaults'
arm of that pair, and from the same state each other arm runs one window:

* ``lfdem``: LF_DEM's scheme (``params.LFDEM_SCHEME``: explicit springs, a fixed disp_max
  1e-3, CG tolerance 1e-6, no reduction) at the same kn (unstable above kn ~ 1e5; with the
  step law: ``springs=explicit+disp_max=0.001+solver_tol=1e-06+solver_reduction=1.0``);
* ``kn2``: the defaults at twice the tuned kn and kt (the rigid-limit check; with
  ``--kn-factor F`` the mother itself runs at F times the tuned kn after the transient, and
  ``--relax`` strain more before its first pair, so ``kn2`` compares 2F with F);
* ``restart``: the defaults themselves, rebuilt from the state (a control: it must follow the
  mother run, so its difference is 0 to rounding);
* ``SETTING=VALUE[+SETTING=VALUE]``: the defaults with ModelParams settings changed, a CPU
  lever under test (e.g. ``disp_max=0.004``).

Per pair and quantity q (eta_r, N1, N2, Pi) the window means give d = q_arm - q_defaults;
the script prints, per case, the mean of d over the pairs relative to the mean of q under the
defaults, its standard error (pairs - 1 dof; pairs from one mother are one window apart, and
the windows' state memory is shorter than that), the same over the first and second half of
each window (a drift of the paired difference, i.e. a structural bias, would make the second
half differ), and the CPU seconds per strain of each arm. ``--json`` keeps the window means
(rewritten after every mother run, so a stopped campaign keeps what it made), ``--from-json``
re-summarises saved runs.

Usage: python validation/paired_schemes.py [--cases mono_0.60,bi_d4_z0.65_0.60,...]
       [--n 250] [--seeds 1,2] [--pairs 5] [--window 1] [--transient 1] [--arms lfdem,kn2]
       [--kn-factor 1 --relax 0.5] [--jobs 2] [--json FILE | --from-json FILE ...]
A case is ``<case name>_<phi>`` with the case grammar of :mod:`polysusp.case`.
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import json
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import replace

import numpy as np
from common import sampled_run, shear

from polysusp.api import case_radii
from polysusp.files import write_text
from polysusp.sim.engine import Engine
from polysusp.sim.initial import random_configuration
from polysusp.sim.params import LFDEM_SCHEME, ModelParams
from polysusp.sim.stiffness import StiffnessTuner, initial_stiffness
from polysusp.stats import t_factor

FIELDS = ("eta_r", "N1", "N2", "Pi")
DEFAULT_CASES = "mono_0.60,bi_d4_z0.65_0.60,lognormal_a0.30_0.58"
SAMPLE = 0.01  # strain between samples, as production runs


def arm_params(arm: str, tuned: ModelParams) -> ModelParams:
    """The ModelParams of one arm, from the defaults at the tuned kn."""
    if arm in ("defaults", "restart"):
        return tuned
    if arm == "lfdem":
        return replace(tuned, **LFDEM_SCHEME)
    if arm == "kn2":
        return replace(tuned, kn=2.0 * tuned.kn, kt=2.0 * tuned.kt)
    if "=" in arm:  # a lever under test: the defaults with settings changed, disp_max=4e-3+...
        fields = {f.name for f in dataclasses.fields(ModelParams)}
        change = {}
        for item in arm.split("+"):
            key, _, value = item.partition("=")
            if key not in fields or key in ("kn", "kt"):
                raise SystemExit(f"arm {arm!r}: {key!r} is not a ModelParams setting to vary")
            kind = type(getattr(tuned, key))
            try:
                change[key] = kind(value)
            except ValueError:
                raise SystemExit(f"arm {arm!r}: {value!r} is not a {kind.__name__}") from None
        return replace(tuned, **change)
    raise SystemExit(f"unknown arm {arm!r}; use lfdem, kn2, restart or SETTING=VALUE[+...]")


def window_means(eng: Engine, window: float) -> tuple[dict, float]:
    """Advance ``eng`` by ``window`` strain; the window's mean of each of FIELDS, its series
    (rows strain since the split, *FIELDS; the shared state itself left out), the mean max
    overlap, and the CPU seconds."""
    t0, s0 = time.process_time(), eng.strain
    rows = sampled_run(eng, s0 + window, FIELDS + ("max_overlap",), SAMPLE)
    cpu = time.process_time() - t0
    s, v = rows[1:, 0] - s0, rows[1:, 1:]  # row 0 is the shared state itself
    out = {q: float(v[:, j].mean()) for j, q in enumerate(FIELDS)}
    out["max_overlap"] = float(v[:, -1].mean())
    out["series"] = [[round(float(x), 4), *map(float, row)] for x, row in zip(s, v[:, :-1])]
    return out, cpu


def mother(task: dict) -> dict:
    """One case and seed: transient with kn tuning, then ``pairs`` windows of every arm."""
    name, phi = task["case"].rsplit("_", 1)
    phi = float(phi)
    a, _ = case_radii(name, task["n"])
    x, box = random_configuration(a, phi, task["seed"])
    kn = initial_stiffness(phi)
    eng = Engine(x, a, box, ModelParams(kn=kn))
    tuner = StiffnessTuner(transient=task["transient"])
    t0 = time.process_time()
    while True:
        smp = eng.sample()
        new = tuner.update(eng.strain, float(smp.max_overlap), float(eng.params.kn))
        if new is not None and new != eng.params.kn:
            eng.set_stiffness(new, float(eng.params.kt) * new / float(eng.params.kn))
        if eng.strain >= task["transient"] - 1e-12:
            break
        shear(eng, SAMPLE)
    if task.get("kn_factor", 1.0) != 1.0:  # a stiffer mother: scale, then relax
        eng.set_stiffness(task["kn_factor"] * float(eng.params.kn),
                          task["kn_factor"] * float(eng.params.kt))
        shear(eng, task["relax"])
    tuned = eng.params
    out = {**task, "kn": float(tuned.kn), "transient_cpu": time.process_time() - t0,
           "pairs": []}
    for i in range(task["pairs"]):
        state = eng.get_state()
        pair = {"strain": float(eng.strain)}
        pair["defaults"], pair["defaults_cpu"] = window_means(eng, task["window"])
        for arm in task["arms"]:
            other = Engine.from_state(state, arm_params(arm, tuned))
            pair[arm], pair[arm + "_cpu"] = window_means(other, task["window"])
        out["pairs"].append(pair)
        print(f"{task['case']} seed {task['seed']} pair {i + 1}/{task['pairs']} at strain "
              f"{pair['strain']:.2f}: eta_r " + " ".join(
                  f"{arm} {pair[arm]['eta_r']:.1f}" for arm in ("defaults", *task["arms"])),
              flush=True)
    return out


#: strain since the split [strain]: bins of the time-resolved paired difference
SINCE_BINS = (0.0, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0)


def paired(runs: list[dict], arm: str, q: str, lo: float, hi: float) -> tuple[float, float, int]:
    """Mean over all pairs of (arm - defaults) in q over strain (lo, hi] since the split, in %
    of the defaults' window mean of q; its standard error [%] and the number of pairs (nan, nan,
    0 if no pair has samples there). Both arms start from one state, so a bias of the scheme
    shows as a difference that grows from 0; bins before the paths part resolve it far better
    than whole windows."""
    ref = np.mean([abs(p["defaults"][q]) for r in runs for p in r["pairs"]])
    j = 1 + FIELDS.index(q)
    d = []
    for r in runs:
        for p in r["pairs"]:
            a, b = np.array(p[arm]["series"]), np.array(p["defaults"]["series"])
            m = min(len(a), len(b))
            a, b = a[:m], b[:m]
            keep = (b[:, 0] > lo + 1e-9) & (b[:, 0] <= hi + 1e-9)
            if keep.any():
                d.append((a[keep, j] - b[keep, j]).mean())
    if not d:
        return np.nan, np.nan, 0
    d = np.array(d)
    err = d.std(ddof=1) / np.sqrt(len(d)) if len(d) > 1 else np.nan
    return 100 * d.mean() / ref, 100 * err / ref, len(d)


def report(runs: list[dict]) -> None:
    cases = sorted({r["case"] for r in runs})
    for case in cases:
        rs = [r for r in runs if r["case"] == case]
        arms = rs[0]["arms"]
        n_pairs = sum(len(r["pairs"]) for r in rs)
        window = rs[0]["window"]
        kns = ", ".join(f"{r['kn']:g}" for r in rs)
        means = {q: np.mean([p["defaults"][q] for r in rs for p in r["pairs"]]) for q in FIELDS}
        print(f"\n{case}: N = {rs[0]['n']}, seeds {[r['seed'] for r in rs]}, {n_pairs} pairs of "
              f"{window:g} strain, kn {kns}; defaults' means "
              + ", ".join(f"{q} {means[q]:.1f}" for q in FIELDS))
        cpu = {arm: sum(p[arm + "_cpu"] for r in rs for p in r["pairs"]) / (n_pairs * window)
               for arm in ("defaults", *arms)}
        print("  CPU s/strain: " + ", ".join(f"{arm} {cpu[arm]:.0f}" for arm in cpu)
              + f"; transients {sum(r['transient_cpu'] for r in rs):.0f} s")
        k = t_factor(n_pairs - 1)
        for arm in arms:
            print(f"  {arm} - defaults, % of the defaults' mean (+- 1 sigma; "
                  f"{n_pairs - 1} dof, t = {k:.2f} for 95.45 %):")
            for q in FIELDS:
                m, e, _ = paired(rs, arm, q, 0.0, window)
                m1, e1, _ = paired(rs, arm, q, 0.0, 0.5 * window)
                m2, e2, _ = paired(rs, arm, q, 0.5 * window, window)
                flag = "  BEYOND 2 %" if abs(m) - k * e > 2.0 else ""
                print(f"    {q:5s} {m:+6.2f} +- {e:4.2f}   first half {m1:+6.2f} +- {e1:4.2f}"
                      f"   second half {m2:+6.2f} +- {e2:4.2f}{flag}")
            print("    by strain since the split (bin end: mean +- error):")
            for q in FIELDS:
                cells = [(hi, *paired(rs, arm, q, lo, hi))
                         for lo, hi in itertools.pairwise(SINCE_BINS) if lo < window]
                print(f"    {q:5s} " + "  ".join(f"{hi:g}: {m:+.2f}+-{e:.2f}"
                                                 for hi, m, e, n in cells if n))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", default=DEFAULT_CASES)
    ap.add_argument("--n", type=int, default=250)
    ap.add_argument("--seeds", default="1,2")
    ap.add_argument("--pairs", type=int, default=5)
    ap.add_argument("--window", type=float, default=1.0)
    ap.add_argument("--transient", type=float, default=1.0)
    ap.add_argument("--arms", default="lfdem,kn2")
    ap.add_argument("--kn-factor", type=float, default=1.0,
                    help="scale the mother's tuned kn and kt by this after the transient")
    ap.add_argument("--relax", type=float, default=0.5,
                    help="strain the mother runs at the scaled kn before its first pair")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--json")
    ap.add_argument("--from-json", nargs="+")
    args = ap.parse_args()
    if args.from_json:
        runs = []
        for path in args.from_json:
            with open(path) as f:
                runs += json.load(f)
        report(runs)
        return
    for arm in args.arms.split(","):
        arm_params(arm, ModelParams())  # a wrong arm stops here, not after the transients
    tasks = [{"case": case, "seed": int(seed), "n": args.n, "pairs": args.pairs,
              "window": args.window, "transient": args.transient,
              "arms": args.arms.split(","), "kn_factor": args.kn_factor, "relax": args.relax}
             for case in args.cases.split(",") for seed in args.seeds.split(",")]
    t0 = time.time()
    runs = []
    with ProcessPoolExecutor(args.jobs) as pool:
        for done in as_completed([pool.submit(mother, t) for t in tasks]):
            runs.append(done.result())
            if args.json:  # after every mother run, so that a stopped campaign keeps its pairs
                write_text(args.json, json.dumps(runs, indent=1))
    cpu = sum(r["transient_cpu"] + sum(p[k] for p in r["pairs"] for k in p if k.endswith("_cpu"))
              for r in runs)
    print(f"wall {time.time() - t0:.0f} s, CPU of the runs {cpu:.0f} s")
    report(runs)


if __name__ == "__main__":
    main()
