"""Adapter: rule claim_row -> polysusp.analysis (aggregate, fit, claim_row) on one claim's runs."""
from polysusp.analysis.aggregate import build_rheology
from polysusp.analysis.claims import claim_row, write_claims
from polysusp.analysis.fitting import fit_rheology
from polysusp.errors import exit_on_user_error

sm = snakemake  # noqa: F821 (the snakemake object)
with open(sm.log[0], "w") as log, exit_on_user_error(log):
    rheo = build_rheology(list(sm.input.runs), tier=f"claim {sm.wildcards.key}")
    fits = fit_rheology(rheo, min_points=sm.params.min_points)
    row = claim_row(rheo, fits, sm.wildcards.key, phi=sm.params.phi,
                    deltas=tuple(sm.params.deltas),
                    collapse_tolerance=sm.params.collapse_tolerance,
                    plans=dict(sm.params.plans))
    write_claims([row], sm.output.csv, sm.output.tex)
    print(row, file=log)
