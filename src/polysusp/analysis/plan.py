"""Which tier could decide each claim: measured errors projected onto other campaigns.

Input: a claims table (``claims.csv``, :mod:`polysusp.analysis.claims`) measured with one
config, and the configs of other tiers. A tier's statistical budget per (case, phi) is
``N x (strain - transient) x seeds`` [particle-strains] from its ``simulation`` section.
Projection (an assumption, not a measurement): standard errors of time averages of
intensive stresses scale as ``budget^-1/2`` (fluctuations ~ N^-1/2, averages over
uncorrelated strain windows and seeds), so ``error_tier = error * sqrt(budget_measured /
budget_tier)``. Systematic shifts (layering, finite-N bias, short transients) are not
projected. A row is decidable by a tier when its projected error is at most the
error that decides it: ``decision_error`` (centred on our value: if the value stayed, the
interval would then exclude the paper range or every null range), or ``needed_error``
(centred on the paper's value) for a table without it or a row without a value;
``factor = (error / needed)^2`` is the budget multiple it needs.
A tier that names a claim in its groups (key ``claims``) is budgeted on that claim's runs:
the least-run (case, phi) point of those groups (:func:`claim_budget`). A row with fewer
than one degree of freedom (a point it rests on has too few seeds at phi >= 0.58,
:mod:`polysusp.analysis.aggregate`) is decided only by a tier that gives every point of the
claim at least :data:`~polysusp.stats.MIN_SEEDS` seeds: error alone does not make it
decidable.

CPU (``cpu_h``, core-hours): with the measured runs' own CPU seconds (run-file attribute
``cpu_seconds``), a claim needs ``factor x`` the CPU of the runs behind it: those of the
campaign groups that name it (group key ``claims``), else every run of the measured tier
(an upper bound: a claim uses only some of them). Same assumption as above: more strain or
seeds at the same N, errors ~ budget^-1/2. The same run costs different CPU on different
processors and numba versions, so :func:`claims_cpu` also says where the runs' CPU was
measured (the run-file attributes of ``polysusp.sim.output.MACHINE_ATTRS``).
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from ..errors import UserError
from ..sim.output import MACHINE_ATTRS
from ..stats import MIN_SEEDS
from .campaign import claim_keys, claim_runs, expand_campaign, job_index, simulation_settings


def budget(config: dict) -> float:
    """Particle-strains per (case, phi) of a workflow config: N (simulation.n_particles)
    x (strain - transient) x number of seeds."""
    sim = simulation_settings(config)
    return float(sim["n_particles"]) * (float(sim["strain"]) - float(sim["transient"])) * len(
        sim["seeds"])


def claim_budget(config: dict, key: str, index: dict | None = None) -> tuple[float, int]:
    """(particle-strains, seeds) of the least-run (case, phi) point among the runs of the
    groups naming claim ``key`` in a tier's config: sum over its seeds of N x (strain cap -
    transient), the cap being ``max_strain`` for precision-targeted runs (an upper bound).
    Without a group naming it: the tier-wide :func:`budget` and ``simulation.seeds`` if the
    tier names no claim at all, else (0, 0): a tier planned by claims does not run the others.
    ``index``: the campaign's :func:`job_index`, to expand it once for many keys."""
    named = claim_keys(config)
    if key not in named:
        if named:
            return 0.0, 0
        return budget(config), len(simulation_settings(config)["seeds"])
    points: dict[tuple, list[float]] = {}
    for j in claim_runs(config, key, index):
        points.setdefault((j.case, j.phi_str), []).append(
            j.n_particles * (j.strain_cap - j.transient))
    least = min(points.values(), key=sum)
    return float(sum(least)), min(len(v) for v in points.values())


def claim_budgets(config: dict, keys) -> dict[str, tuple[float, int]]:
    """{key: :func:`claim_budget`} for the non-empty ``keys``, the campaign expanded once."""
    index = job_index(expand_campaign(config))
    return {k: claim_budget(config, k, index) for k in keys if k}


def _float(x) -> float:
    """A cell as a float; NaN for a missing or empty one."""
    try:
        return float(x)
    except (TypeError, ValueError):
        return math.nan


def plan(claims: pd.DataFrame, measured: float, tiers: dict[str, float],
         cpu_seconds: dict[str, float] | None = None,
         claim_budgets: dict[str, dict[str, tuple[float, int]]] | None = None,
         measured_budgets: dict[str, float] | None = None) -> pd.DataFrame:
    """Per claim: verdict, error, needed_error, budget factor, the projected error in each
    tier (column ``error_<tier>``) and the first tier (in the given order) whose projected
    error is at most the needed error (``decided_by``; '' if none; 'not run', 'no error' or
    'in the null' where nothing can be projected; 'needs seeds' where a row of 0 degrees of
    freedom would be precise enough but no tier gives its points MIN_SEEDS seeds). Tier
    budgets are ``tiers`` ({name: particle-strains}), per claim key overridden by
    ``claim_budgets`` ({name: {key: (particle-strains, seeds)}}, :func:`claim_budget`); a
    row with dof < 1 needs a tier known to give it MIN_SEEDS seeds. ``measured_budgets``
    ({key: particle-strains}) does the same for the measured tier. With ``cpu_seconds``
    ({claim key: CPU seconds of the runs behind it}, key ``""`` for claims without their own
    runs) also ``cpu_h``: the core-hours that decide it (module docstring)."""
    out = []
    for _, r in claims.iterrows():
        err, decision = float(r["error"]), _float(r.get("decision_error"))
        need = decision if math.isfinite(decision) else float(r["needed_error"])
        key = str(r.get("key", "") or "")
        dof = _float(r.get("dof"))
        dof = math.inf if math.isnan(dof) else dof
        factor = (err / need) ** 2 if need > 0 else math.nan
        row = {"claim": r["claim"], "verdict": r["verdict"], "error": err, "needed_error": need,
               "factor": factor}
        if cpu_seconds is not None:
            cpu = cpu_seconds.get(key, cpu_seconds.get("", math.nan))
            row["cpu_h"] = max(factor, 1.0) * cpu / 3600.0 if math.isfinite(factor) else math.nan
        if r["verdict"] == "not run":
            decided = "not run"
        elif not math.isfinite(err):
            decided = "no error"
        elif not math.isfinite(need):
            decided = "in the null"  # our value lies in the null: no paper-centred bound
        else:
            decided = ""
        short_of_seeds = False
        m = (measured_budgets or {}).get(key) or measured
        for name, b in tiers.items():
            b, seeds = (claim_budgets or {}).get(name, {}).get(key, (b, None))
            proj = err * math.sqrt(m / b) if b > 0 else math.inf
            row[f"error_{name}"] = proj
            if not decided and proj <= need:
                if dof >= 1.0 or (seeds is not None and seeds >= MIN_SEEDS):
                    decided = name
                else:
                    short_of_seeds = True
        row["decided_by"] = decided or ("needs seeds" if short_of_seeds else "")
        out.append(row)
    return pd.DataFrame(out)


def format_plan(table: pd.DataFrame) -> str:
    """Plain-text table of :func:`plan` (one line per claim)."""
    tiers = [c for c in table.columns if c.startswith("error_")]
    cpu = "cpu_h" in table.columns
    head = (f"{'verdict':<13}{'error':>9}{'needed':>9}{'factor':>9}"
            + "".join(f"{c[6:]:>10}" for c in tiers) + (f"{'core-h':>9}" if cpu else "")
            + "  decided by  claim")
    lines = [head]
    for _, r in table.iterrows():
        cells = "".join(f"{r[c]:>10.2g}" for c in tiers) + (f"{r['cpu_h']:>9.3g}" if cpu else "")
        lines.append(f"{r['verdict']:<13}{r['error']:>9.2g}{r['needed_error']:>9.2g}"
                     f"{r['factor']:>9.2g}{cells}  {r['decided_by'] or 'none':<11} {r['claim']}")
    return "\n".join(lines)


def run_cost(path: Path) -> tuple[float, str]:
    """(CPU seconds, where they were measured) of one run file: ``cpu_seconds`` and its
    :data:`~polysusp.sim.output.MACHINE_ATTRS` as "processor (numba X, numpy Y)", or "not
    recorded" for run files written before these were. UserError if the file is missing or
    lacks ``cpu_seconds``."""
    import xarray as xr

    if not path.is_file():
        raise UserError(f"run file {path} does not exist; --runs is the results folder "
                        "of the tier that wrote the claims table")
    with xr.open_dataset(path) as ds:
        if "cpu_seconds" not in ds.attrs:
            raise UserError(f"{path} records no cpu_seconds (written by an older "
                            "version); rerun it or plan without --runs")
        if all(k in ds.attrs for k in MACHINE_ATTRS):
            cpu, numba, numpy = (str(ds.attrs[k]) for k in MACHINE_ATTRS)
            where = f"{cpu} (numba {numba}, numpy {numpy})"
        else:
            where = "not recorded"
        return float(ds.attrs["cpu_seconds"]), where


def claims_cpu(config: dict, root: Path,
               table: pd.DataFrame) -> tuple[dict[str, float], dict[str, int]]:
    """({claim key: CPU seconds of its runs}, {where that CPU was measured: number of runs})
    from the run files under ``root`` (the ``results`` folder of the measured tier) for the
    claims of ``table``: the runs of the groups naming a claim, and under key "" (only if a
    claim has no groups of its own) every run of the tier. Each run file is read once
    (:func:`run_cost`); the second dict counts the runs read."""
    costs: dict[Path, tuple[float, str]] = {}

    def seconds(jobs) -> float:
        total = 0.0
        for j in jobs:
            path = root / Path(j.path).relative_to("results")
            if path not in costs:
                costs[path] = run_cost(path)
            total += costs[path][0]
        return total

    named = set(claim_keys(config))
    keys = [str(k) for k in table["key"]] if "key" in table.columns else []
    jobs = expand_campaign(config)
    index = job_index(jobs)
    out = {k: seconds(claim_runs(config, k, index)) for k in dict.fromkeys(keys) if k in named}
    if len(out) < len(keys) or not keys:
        out[""] = seconds(jobs)
    machines: dict[str, int] = {}
    for _, where in costs.values():
        machines[where] = machines.get(where, 0) + 1
    return out, machines
