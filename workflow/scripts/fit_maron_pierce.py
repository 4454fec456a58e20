"""Adapter: rule fit_maron_pierce -> polysusp.analysis.fitting.fit_rheology."""
import sys

import xarray as xr

from polysusp.analysis.fitting import fit_rheology, write_fits
from polysusp.errors import UserError

sm = snakemake  # noqa: F821 (the snakemake object)
with open(sm.log[0], "w") as log:
    try:
        with xr.open_dataset(sm.input.rheology, engine="netcdf4") as rheo:
            fits = fit_rheology(rheo.load(), min_points=sm.params.min_points,
                                source=str(sm.input.rheology))
    except UserError as exc:
        print(f"polysusp: error: {exc}", file=log)
        sys.exit(f"polysusp: error: {exc}")
    write_fits(fits, sm.output.nc, sm.output.csv)
    print(fits[["phi_m", "phi_m_err", "chi2_red", "n_points"]].to_dataframe(), file=log)
    print("collapse RMS ln residual:", fits.attrs["collapse_rms_log_residual"], file=log)
