"""Adapter: rule claims_table -> polysusp.analysis.claims."""
from polysusp.analysis.claims import claims_table, write_claims
from polysusp.errors import exit_on_user_error
from polysusp.files import read_netcdf
from polysusp.predict.validate import predicted_claims, read_table

sm = snakemake  # noqa: F821 (the snakemake object)
with open(sm.log[0], "w") as log, exit_on_user_error(log):
    rows = claims_table(read_netcdf(sm.input.rheology, "dataset"),
                        read_netcdf(sm.input.fits, "fit file"), phi=sm.params.phi,
                        deltas=tuple(sm.params.deltas),
                        collapse_tolerance=sm.params.collapse_tolerance,
                        extra=predicted_claims(read_table(sm.input.predicted)),
                        plans=dict(sm.params.plans))
    write_claims(rows, sm.output.csv, sm.output.tex)
    for r in rows:
        print(r, file=log)
