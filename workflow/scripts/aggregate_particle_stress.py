"""Adapter: rule aggregate_particle_stress -> polysusp.analysis.aggregate.build_particle_stress."""
import sys

from polysusp.analysis.aggregate import build_particle_stress, write_dataset
from polysusp.errors import UserError

sm = snakemake  # noqa: F821 (the snakemake object)
with open(sm.log[0], "w") as log:
    try:
        ds = build_particle_stress(list(sm.input.runs), tier=sm.params.tier)
    except UserError as exc:
        print(f"polysusp: error: {exc}", file=log)
        sys.exit(f"polysusp: error: {exc}")
    write_dataset(ds, sm.output[0])
    print(f"{ds.sizes['case']} cases, phi={ds.attrs['phi']}", file=log)
