"""Commands of the analysis stage (the workflow rules call the same functions).

* ``polysusp campaign CONFIG...``: the job grid of merged config files, with the cost estimate.
* ``polysusp aggregate {rheology,particle-stress,pair-distribution} OUT.nc RUN.nc...``.
* ``polysusp fit RHEOLOGY.nc --nc OUT.nc --csv OUT.csv``: Maron-Pierce fits.
* ``polysusp claims RHEOLOGY.nc FITS.nc --csv OUT.csv --tex OUT.tex``: the claims table.
* ``polysusp claims-plan CLAIMS.csv --measured CONFIG... [--tier NAME=CONFIG[,CONFIG]]``:
  per claim the needed error and the tier whose projected error reaches it.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from ..errors import UserError


def _merge(base: dict, over: dict) -> dict:
    """Recursive dict merge as Snakemake does for --configfile (lists are replaced)."""
    out = dict(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def _load_configs(paths: list[str]) -> dict:
    import yaml

    cfg: dict = {}
    for p in paths:
        if not Path(p).is_file():
            raise UserError(f"config file {p} does not exist")
        with open(p) as fh:
            cfg = _merge(cfg, yaml.safe_load(fh) or {})
    return cfg


def _campaign(args) -> int:
    from . import campaign as cp

    cfg = _load_configs(args.configs)
    jobs = cp.expand_campaign(cfg)
    sim = cp.simulation_settings(cfg)
    cost = sim["cost"]
    secs = [cp.run_seconds(j.n_particles, j.strain_cap, cost) for j in jobs]
    fams = Counter(cp.Case.parse(c).family for c in cp.cases_of(jobs))
    print(f"tier {cfg.get('tier', '?')}: {len(jobs)} runs, {len(cp.cases_of(jobs))} cases "
          f"({', '.join(f'{n} {f}' for f, n in sorted(fams.items()))})")
    print(f"N {sorted({j.n_particles for j in jobs})}, strain {sorted({j.strain for j in jobs})},"
          f" seeds {sorted({j.seed for j in jobs})}, phi {sorted({j.phi for j in jobs})}")
    targeted = [j for j in jobs if j.target_error is not None]
    if targeted:
        print(f"{len(targeted)} runs precision-targeted (target_error "
              f"{sorted({j.target_error for j in targeted})}, up to max_strain "
              f"{sorted({j.max_strain for j in targeted})}): costed at their cap")
    core_h = sum(secs) / 3600.0
    print(f"estimated cost: {core_h:.2f} core-hours, {core_h / args.cores:.2f} h on "
          f"{args.cores} cores (cost model simulation.cost, no safety factor)")
    if args.list:
        for j, s in zip(jobs, secs):
            cap = f"-{j.max_strain:g}" if j.target_error is not None else ""
            print(f"{j.path}\tN={j.n_particles}\tstrain={j.strain:g}{cap}\t~{s / 60:.1f} min")
    return 0


def _aggregate(args) -> int:
    from . import aggregate as ag

    build = {"rheology": ag.build_rheology, "particle-stress": ag.build_particle_stress,
             "pair-distribution": ag.build_pair_distribution}[args.dataset]
    ds = build(list(args.runs), tier=args.tier)
    ag.write_dataset(ds, args.output)
    print(f"wrote {args.output} ({dict(ds.sizes)})")
    return 0


def _fit(args) -> int:
    import xarray as xr

    from .fitting import fit_rheology, write_fits

    with xr.open_dataset(args.rheology) as rheo:
        fits = fit_rheology(rheo.load(), min_points=args.min_points, source=args.rheology)
    write_fits(fits, args.nc, args.csv)
    print(f"wrote {args.nc}, {args.csv}; collapse RMS ln residual "
          f"{fits.attrs['collapse_rms_log_residual']:.3g}")
    return 0


def _claims(args) -> int:
    import xarray as xr

    from .claims import claims_table, write_claims

    with xr.open_dataset(args.rheology) as rheo, xr.open_dataset(args.fits) as fits:
        rows = claims_table(rheo.load(), fits.load(), phi=args.phi)
    write_claims(rows, args.csv, args.tex)
    for r in rows:
        print(f"{r['verdict']:>12}  {r['claim']}: ours {r['our_value']:.3g} +- "
              f"{r['error']:.2g} (paper {r['paper_value']}; needed error {r['needed_error']:.2g})")
    return 0


#: tiers of this repository, as --configfile lists applied on config/config.yaml
TIERS = {"default": ["config/config.yaml"],
         "paper": ["config/config.yaml", "config/paper.yaml"]}


def _claims_plan(args) -> int:
    import pandas as pd

    from .plan import budget, claim_budgets, claims_cpu, format_plan, plan

    if not Path(args.claims).is_file():
        raise UserError(f"claims table {args.claims} does not exist; build it with "
                        "snakemake claims_table (or polysusp claims)")
    table = pd.read_csv(args.claims, keep_default_na=False, na_values=["nan"])
    missing = {"claim", "verdict", "error", "needed_error"} - set(table.columns)
    if missing:
        raise UserError(f"{args.claims} lacks columns {sorted(missing)}; rebuild it")
    tiers = dict(TIERS)
    for spec in args.tier or []:
        name, sep, files = spec.partition("=")
        if not sep or not files:
            raise UserError(f"--tier {spec!r}: write NAME=CONFIG[,CONFIG...]")
        tiers[name] = files.split(",")
    config = _load_configs(args.measured)
    measured = budget(config)
    configs = {name: _load_configs(files) for name, files in tiers.items()}
    budgets = {name: budget(cfg) for name, cfg in configs.items()}
    keys = [str(k) for k in table["key"]] if "key" in table.columns else []
    per_claim = {name: claim_budgets(cfg, keys) for name, cfg in configs.items()}
    print(f"measured budget {measured:g} particle-strains per (case, phi); "
          + ", ".join(f"{n} {b:g} (x{b / measured:.3g})" for n, b in budgets.items()))
    own = {k: b for k, (b, _) in claim_budgets(config, keys).items()}
    cpu, machines = claims_cpu(config, Path(args.runs), table) if args.runs else (None, {})
    print(format_plan(plan(table, measured, budgets, cpu, per_claim, own)))
    if cpu is not None:
        print("CPU measured on: " + "; ".join(f"{where}: {n} runs"
                                              for where, n in machines.items()))
    return 0


def register(subparsers) -> None:
    """Add ``campaign``, ``aggregate``, ``fit``, ``claims`` and ``claims-plan``."""
    p = subparsers.add_parser("campaign", help="list the runs of a campaign and their cost",
                              description="Expand config files (later ones override earlier "
                                          "ones, as with snakemake --configfile) into runs.")
    p.add_argument("configs", nargs="+", help="config files, e.g. config/config.yaml "
                                              "config/paper.yaml")
    p.add_argument("--cores", type=int, default=2, help="cores for the wall-time estimate (2)")
    p.add_argument("--list", action="store_true", help="print every run")
    p.set_defaults(func=_campaign)

    p = subparsers.add_parser("aggregate", help="run files -> one dataset (netCDF)")
    p.add_argument("dataset", choices=("rheology", "particle-stress", "pair-distribution"))
    p.add_argument("output", help="dataset file to write")
    p.add_argument("runs", nargs="+", help="run files .../case~C/phi~P/seed~S.nc")
    p.add_argument("--tier", default="unknown", help="tier recorded in the dataset")
    p.set_defaults(func=_aggregate)

    p = subparsers.add_parser("fit", help="Maron-Pierce fits of a rheology dataset")
    p.add_argument("rheology")
    p.add_argument("--nc", required=True, help="fits netCDF to write")
    p.add_argument("--csv", required=True, help="fits CSV to write")
    p.add_argument("--min-points", type=int, default=3, help="fewest phi per fit (3)")
    p.set_defaults(func=_fit)

    p = subparsers.add_parser("claims", help="the paper's statements checked on our data")
    p.add_argument("rheology")
    p.add_argument("fits")
    p.add_argument("--csv", required=True)
    p.add_argument("--tex", required=True)
    p.add_argument("--phi", type=float, default=0.6, help="phi of the reductions (0.6)")
    p.set_defaults(func=_claims)

    p = subparsers.add_parser(
        "claims-plan", help="per claim: the error needed to decide it and which tier gives it",
        description="Projects the errors of a claims table onto other tiers, assuming errors "
                    "scale as (N x strain x seeds)^-1/2 (polysusp.analysis.plan).")
    p.add_argument("claims", help="claims.csv")
    p.add_argument("--measured", nargs="+", required=True,
                   help="config files of the run that produced the table, e.g. "
                        "config/config.yaml config/smoke.yaml")
    p.add_argument("--tier", action="append",
                   help="extra tier NAME=CONFIG[,CONFIG...] (default and paper are built in)")
    p.add_argument("--runs", metavar="RESULTS",
                   help="the results folder of the measured tier: adds the core-hours each "
                        "claim needs, from its runs' own CPU seconds")
    p.set_defaults(func=_claims_plan)
