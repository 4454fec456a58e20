"""Adapter: rule paper_snippets -> polysusp.figures.snippets.write_snippets."""
from polysusp.errors import exit_on_user_error
from polysusp.figures.snippets import write_snippets

smk = snakemake  # noqa: F821 (the snakemake object)
with open(smk.log[0], "w") as log, exit_on_user_error(log):
    texts = write_snippets(dict(smk.params.summary), smk.input.rheology, smk.input.fits,
                           smk.input.claims, smk.params.outdir,
                           predictions=smk.input.predictions,
                           prediction_claim=smk.params.prediction_claim)
    print("wrote " + ", ".join(sorted(texts)), file=log)
