# Aggregation stage: run files -> results/datasets/{rheology,particle_stress,pair_distribution}.nc
# (docs/design.md "Datasets") and illustration.nc (the two runs of figure 1). Logic:
# polysusp.analysis.aggregate and .illustration; run selections:
# polysusp.analysis.campaign.CampaignRules.dataset_files, .illustration.runs_for_config.
# (snakemake --lint asks for conda/containers: none are reachable here, see docs/design.md.)
from polysusp.analysis.campaign import cases_of
from polysusp.analysis.illustration import runs_for_config


AGG_PARAMS = {
    "tier": config["tier"],
}


rule aggregate_rheology:
    """Time averages and their errors (polysusp.stats) of every run: results/datasets/rheology.nc."""
    input:
        runs=config_guarded(CAMPAIGN.dataset_files("rheology")),
        src=package_sources("analysis"),
    output:
        ensure(RHEOLOGY, non_empty=True),
    log:
        "results/logs/aggregate/rheology.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=20,
    params:
        **AGG_PARAMS,
        cases=cases_of(SIM_JOBS),
        phis=sorted({job.phi for job in SIM_JOBS}),
    script:
        "../scripts/aggregate_rheology.py"


rule aggregate_particle_stress:
    """Per-particle stresslets vs radius (polydisperse + equivalent): particle_stress.nc."""
    input:
        runs=config_guarded(CAMPAIGN.dataset_files("particle_stress")),
        src=package_sources("analysis"),
    output:
        ensure(PARTICLE_STRESS, non_empty=True),
    log:
        "results/logs/aggregate/particle_stress.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        tier=config["tier"],
    script:
        "../scripts/aggregate_particle_stress.py"


rule aggregate_pair_distribution:
    """g_ij(x, y) of the bidisperse cases of one delta and phi: pair_distribution.nc."""
    input:
        runs=config_guarded(CAMPAIGN.dataset_files("pair_distribution")),
        src=package_sources("analysis"),
    output:
        ensure(PAIR_DISTRIBUTION, non_empty=True),
    log:
        "results/logs/aggregate/pair_distribution.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        tier=config["tier"],
    script:
        "../scripts/aggregate_pair_distribution.py"


rule aggregate_illustration:
    """Radii, snapshots and box of the two runs sliced in figure 1: illustration.nc."""
    input:
        run_poly=config_guarded(lambda w: runs_for_config(config)["poly_path"]),
        run_eqbi=config_guarded(lambda w: runs_for_config(config)["eqbi_path"]),
        src=package_sources("analysis"),
    output:
        ensure(ILLUSTRATION, non_empty=True),
    log:
        "results/logs/aggregate/illustration.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        tier=config["tier"],
        choice=config_guarded(lambda w: runs_for_config(config)),
    script:
        "../scripts/aggregate_illustration.py"


ALL_TARGETS.extend(
    [
        RHEOLOGY,
        PARTICLE_STRESS,
        PAIR_DISTRIBUTION,
        ILLUSTRATION,
    ]
)
