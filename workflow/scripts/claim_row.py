"""Adapter: rule claim_row -> polysusp.analysis (aggregate, fit, claim_row) on one claim's runs;
a prediction claim (predicted_phi_m_<case>) also builds the phi_m map of those runs and reads
the case's sampled radii (polysusp.predict.validate.case_claims)."""
from polysusp.analysis.aggregate import build_rheology
from polysusp.analysis.claims import claim_row, write_claims
from polysusp.analysis.fitting import fit_rheology
from polysusp.errors import exit_on_user_error
from polysusp.predict.validate import case_claims, prediction_key_case
from polysusp.psd.io import read_dataset

sm = snakemake  # noqa: F821 (the snakemake object)
with open(sm.log[0], "w") as log, exit_on_user_error(log):
    rheo = build_rheology(list(sm.input.runs), tier=f"claim {sm.wildcards.key}")
    fits = fit_rheology(rheo, min_points=sm.params.min_points)
    case = prediction_key_case(sm.wildcards.key)
    extra = case_claims(fits, rheo, {case: read_dataset(sm.input.radii[0])["radius"].values}
                        ) if case else []
    row = claim_row(rheo, fits, sm.wildcards.key, phi=sm.params.phi,
                    deltas=tuple(sm.params.deltas),
                    collapse_tolerance=sm.params.collapse_tolerance,
                    plans=dict(sm.params.plans), extra=extra)
    write_claims([row], sm.output.csv, sm.output.tex)
    print(row, file=log)
