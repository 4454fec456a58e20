"""Adapter: rule psd_equivalent -> polysusp.psd.equivalent_case."""
import sys

from polysusp.errors import UserError
from polysusp.psd import equivalent_case
from polysusp.psd.io import read_dataset, write_dataset

with open(snakemake.log[0], "w") as log:  # noqa: F821 (the snakemake object)
    try:
        ds = equivalent_case(**snakemake.params.kwargs, psd=read_dataset(snakemake.input.psd))  # noqa: F821
    except UserError as exc:
        print(f"polysusp: error: {exc}", file=log)
        sys.exit(f"polysusp: error: {exc}")
    write_dataset(ds, snakemake.output[0])  # noqa: F821
    print({k: ds.attrs[k] for k in ("case", "delta", "zeta_target", "zeta", "n_large")}, file=log)
