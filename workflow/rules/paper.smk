# The manuscript: generated snippets (numbers of the text), the phi_m table (LaTeX and Typst),
# the Typst renderings of Tables 1, 2 and the claims table, and the PDF compiled from
# paper/paper.typ by Typst (the `typst` package from PyPI; no TeX, nothing outside pip).
# Logic: polysusp.figures.snippets, polysusp.psd.tables and polysusp.figures.typeset.
# The snippets take the predictions of predict.smk as data (the table phi_m_predicted.csv and
# the statement of its rows in the claims table): polysusp.figures imports nothing of predict.
# Lint: the per-rule conda warning is kept for the reason given in figures.smk.
from polysusp.figures.snippets import campaign_summary
from polysusp.predict.validate import PREDICTION_CLAIM

PAPER = config["paper"]
# the manuscript source lives in the repository, also when running with --directory elsewhere
PAPER_SOURCE = (
    str(REPO / PAPER["source"])
    if not Path(PAPER["source"]).is_absolute()
    else PAPER["source"]
)
PAPER_GENERATED = "results/paper/generated"
PAPER_SNIPPETS = [
    f"{PAPER_GENERATED}/{n}.typ" for n in ("parameters", "highlights", "scorecard")
]
PAPER_TABLES = [
    f"results/tables/{n}.typ" for n in ("table1", "table2", "phi_m", "claims")
]
PAPER_SRC = [*FIG_SRC, *package_sources("markup")]
PAPER_FIGURES = [
    *(f for f in rules.figures.input if f.endswith(".pdf")),
    "results/figures/phi_m_predicted.pdf",  # rule phi_m_predicted (predict.smk)
]


rule table_phi_m:
    """Table of the Maron-Pierce phi_m of every fitted suspension (LaTeX and Typst)."""
    input:
        fits=MARON_PIERCE,
        src=PAPER_SRC,
    output:
        tex="results/tables/phi_m.tex",
        typ="results/tables/phi_m.typ",
    log:
        "results/logs/paper/table_phi_m.log",
    localrule: True
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/table_phi_m.py"


rule paper_tables:
    """Tables 1, 2 and the claims table in Typst, from the same rows as their .tex files."""
    localrule: True
    input:
        samples=list(psd_table2_samples().values()),
        claims="results/tables/claims.csv",
        src=[*package_sources("psd"), *PAPER_SRC],
    output:
        table1="results/tables/table1.typ",
        table2="results/tables/table2.typ",
        claims="results/tables/claims.typ",
    log:
        "results/logs/paper/paper_tables.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        alphas=PSD["table_alphas"],
    script:
        "../scripts/paper_tables.py"


rule paper_snippets:
    """Typst bindings of every generated number of the manuscript."""
    input:
        rheology=RHEOLOGY,
        fits=MARON_PIERCE,
        claims="results/tables/claims.csv",
        predictions="results/fits/phi_m_predicted.csv",  # rule phi_m_predicted (predict.smk)
        src=PAPER_SRC,
    output:
        PAPER_SNIPPETS,
    log:
        "results/logs/paper/snippets.log",
    localrule: True
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        summary=lambda w: campaign_summary(config),
        outdir=lambda w, output: str(Path(output[0]).parent),
        # its "{case}" is not a wildcard: a function keeps Snakemake from expanding it
        prediction_claim=lambda w: PREDICTION_CLAIM,
    script:
        "../scripts/paper_snippets.py"


rule paper:
    """Manuscript PDF: paper/paper.typ with every figure, table and snippet (Typst)."""
    input:
        source=PAPER_SOURCE,
        snippets=PAPER_SNIPPETS,
        tables=PAPER_TABLES,
        figures=PAPER_FIGURES,
        src=PAPER_SRC,
    output:
        pdf=ensure("results/paper/paper.pdf", non_empty=True),
    log:
        "results/logs/paper/paper.log",
    benchmark:
        "results/benchmarks/paper/paper.tsv"
    localrule: True
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        # where the manuscript finds them (sys.inputs), relative to the working directory
        dirs={
            "figures": str(Path(PAPER_FIGURES[0]).parent),
            "tables": str(Path(PAPER_TABLES[0]).parent),
            "generated": PAPER_GENERATED,
        },
        check=PAPER["check_captions"],
    script:
        "../scripts/paper.py"


ALL_TARGETS.extend(rules.table_phi_m.output + rules.paper.output)
