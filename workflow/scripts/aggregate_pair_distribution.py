"""Adapter: rule aggregate_pair_distribution -> polysusp.analysis.aggregate.build_pair_distribution."""
import sys

from polysusp.analysis.aggregate import build_pair_distribution, write_dataset
from polysusp.errors import UserError

sm = snakemake  # noqa: F821 (the snakemake object)
with open(sm.log[0], "w") as log:
    try:
        ds = build_pair_distribution(list(sm.input.runs), tier=sm.params.tier)
    except UserError as exc:
        print(f"polysusp: error: {exc}", file=log)
        sys.exit(f"polysusp: error: {exc}")
    write_dataset(ds, sm.output[0])
    print(f"cases {list(ds['case'].values)}, grid {ds.sizes['x']}x{ds.sizes['y']}", file=log)
