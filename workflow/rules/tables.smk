# Tables of the paper. Table 1: distribution parameters; Table 2: alpha, S and the equivalent
# bidisperse delta, zeta of each distribution (analytic, and of the sampled cases).


rule table1:
    """Table 1 (parameters of the normal and log-normal distributions) as LaTeX."""
    input:
        src=package_sources("psd"),
    output:
        tex="results/tables/table1.tex",
    params:
        alphas=PSD["table_alphas"],
    log:
        "results/logs/tables/table1.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/table1.py"


rule table2:
    """Table 2 as CSV and LaTeX, analytic values and those of the sampled cases."""
    input:
        samples=list(psd_table2_samples().values()),
        src=package_sources("psd"),
    output:
        csv="results/tables/table2.csv",
        tex="results/tables/table2.tex",
    params:
        alphas=PSD["table_alphas"],
    log:
        "results/logs/tables/table2.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/table2.py"


ALL_TARGETS.extend(rules.table1.output + rules.table2.output)
