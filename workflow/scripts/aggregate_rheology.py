"""Adapter: rule aggregate_rheology -> polysusp.analysis.aggregate.build_rheology."""
from polysusp.analysis.aggregate import build_rheology, write_dataset
from polysusp.errors import exit_on_user_error

sm = snakemake  # noqa: F821 (the snakemake object)
with open(sm.log[0], "w") as log, exit_on_user_error(log):
    ds = build_rheology(list(sm.input.runs), tier=sm.params.tier,
                        cases=list(sm.params.cases), phis=list(sm.params.phis))
    write_dataset(ds, sm.output[0])
    print(f"{ds.sizes['case']} cases x {ds.sizes['phi']} phi, {int(ds['mask'].sum())} simulated,"
          f" {len(sm.input.runs)} run files", file=log)
