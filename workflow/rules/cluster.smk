# Cluster execution: rules that always run where Snakemake itself runs (the login node), never
# as cluster jobs. They take seconds and read only small datasets; submitting each would cost
# more in queue latency than the work itself. Has no effect on local runs.
# Simulations and aggregations stay cluster jobs; their resources (runtime, mem_mb scaled with
# N, strain and the retry attempt) are declared in the rules themselves
# (workflow/rules/simulate.smk -> polysusp.analysis.campaign.estimate_resources).
# Included automatically by the Snakefile (every extra *.smk in workflow/rules/).
# Names of rules that do not exist give a warning, not an error.


localrules:
    psd_equivalent,
    fig_psd_pdf,
    fig_psd_hist,
    table1,
    table2,
    fit_maron_pierce,
    claims_table,
    fig_illustration,
    fig_eta_zeta,
    fig_bidisperse_rheology,
    fig_pair_distribution,
    fig_collapse,
    fig_collapse_poly,
    fig_poly_rheology,
    fig_particle_stress,
    table_phi_m,
    paper_snippets,
    paper,
