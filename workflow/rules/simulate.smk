# Simulation stage: one job per (case, phi, seed) of the campaign, each writing one run file
# results/runs/case~{case}/phi~{phi}/seed~{seed}.nc with `polysusp simulate`.
# The grid (config `simulation` + `campaign`) and every input/params/resources function are
# polysusp.analysis.campaign.CampaignRules (CAMPAIGN, common.smk); nothing but wiring here.
# Radii: mono/bidisperse from the command line, polysusp and equivalent-bidisperse cases from
# results/psd/<case>.nc.
# (snakemake --lint asks for conda/containers: none are reachable here, see docs/design.md.)
import sys as _sys

from polysusp.analysis.campaign import CASE_PATTERN


rule simulate:
    """One LF-DEM run of the campaign (polysusp simulate); resumes from its checkpoint."""
    input:
        unpack(CAMPAIGN.radius_input),
        src=package_sources("sim", "psd", "errors", "cli", "stats"),
    output:
        ensure("results/runs/case~{case}/phi~{phi}/seed~{seed}.nc", non_empty=True),
    log:
        "results/logs/simulate/case~{case}/phi~{phi}/seed~{seed}.log",
    benchmark:
        "results/benchmarks/simulate/case~{case}/phi~{phi}/seed~{seed}.tsv"
    wildcard_constraints:
        case=CASE_PATTERN,
        phi=r"\d\.\d\d",
        seed=r"\d+",
    threads: SIM["threads"]
    resources:
        runtime=lambda wc, attempt: CAMPAIGN.resources(wc, attempt)["runtime"],
        mem_mb=lambda wc, attempt: CAMPAIGN.resources(wc, attempt)["mem_mb"],
    params:
        run=CAMPAIGN.params,
    shell:
        "polysusp simulate {params.run[radius_args]} --phi {wildcards.phi}"
        " --seed {wildcards.seed} --strain {params.run[strain]}"
        " --transient {params.run[transient]} --sample-interval {params.run[sample_interval]}"
        " --snapshots {params.run[snapshots]} --threads {threads} {params.run[model_args]}"
        " {params.run[stop_args]}"
        " --checkpoint-every {params.run[checkpoint_every]} --resume --keep-checkpoint"
        " -o {output} >> {log} 2>&1"


rule runs:
    """Every run file of the campaign."""
    input:
        RUN_FILES,


# `polysusp simulate --keep-checkpoint` leaves a final checkpoint beside each run file: if a
# scheduler reports a finished job as failed (SLURM: a run that ends between its time limit
# and the kill is TIMEOUT) and Snakemake deletes the run file, the retry rewrites it from that
# checkpoint at once instead of starting again. When Snakemake ends (not in dry runs), the
# checkpoints of runs whose run file exists are removed.
def _remove_finished_checkpoints():
    from polysusp.sim.checkpoint import remove_finished_checkpoints

    removed = remove_finished_checkpoints("results/runs")
    if removed:
        print(f"polysusp: removed {removed} checkpoint(s) of finished runs", file=_sys.stderr)


def _stop_rate_limiter_timers():
    """Cancel the pending re-evaluation timers of Snakemake's job rate limiter (one
    threading.Timer chain per finished job, a span apart: 10 s in profiles/default), which
    would otherwise keep the finished Snakemake process alive until the last one fires."""
    import threading

    for thread in threading.enumerate():
        if isinstance(thread, threading.Timer):
            thread.cancel()


onsuccess:
    _remove_finished_checkpoints()
    _stop_rate_limiter_timers()


onerror:
    _remove_finished_checkpoints()
    _stop_rate_limiter_timers()
