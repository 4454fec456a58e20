"""Adapter: rule claims_table -> polysusp.analysis.claims."""
import sys

import xarray as xr

from polysusp.analysis.claims import claims_table, write_claims
from polysusp.errors import UserError

sm = snakemake  # noqa: F821 (the snakemake object)
with open(sm.log[0], "w") as log:
    try:
        with xr.open_dataset(sm.input.rheology) as rheo, xr.open_dataset(sm.input.fits) as fits:
            rows = claims_table(rheo.load(), fits.load(), phi=sm.params.phi,
                                deltas=tuple(sm.params.deltas),
                                collapse_tolerance=sm.params.collapse_tolerance)
    except UserError as exc:
        print(f"polysusp: error: {exc}", file=log)
        sys.exit(f"polysusp: error: {exc}")
    write_claims(rows, sm.output.csv, sm.output.tex)
    for r in rows:
        print(r, file=log)
