# Simulation stage: one job per (case, phi, seed) of the campaign, each writing one run file
# results/runs/case~{case}/phi~{phi}/seed~{seed}.nc with `polysusp simulate`.
# The grid (config `simulation` + `campaign`) is expanded by polysusp.analysis.campaign;
# nothing but wiring here. Radii: mono/bidisperse from the command line, polydisperse and
# equivalent-bidisperse cases from the psd stage's results/psd/<case>.nc.
import sys as _sys

from polysusp.analysis import campaign as _campaign
from polysusp.errors import UserError as _UserError

try:
    SIM = _campaign.simulation_settings(config)
    SIM_JOBS = _campaign.expand_campaign(config)
except _UserError as _exc:
    print(f"polysusp: config error: {_exc}", file=_sys.stderr)
    _sys.exit(2)
SIM_INDEX = _campaign.job_index(SIM_JOBS)
RUN_FILES = [job.path for job in SIM_JOBS]
PSD_N = config.get("psd", {}).get("n_particles", 1000)


def sim_job(wildcards):
    """The campaign job named by the wildcards (a run outside the campaign is an error)."""
    key = (wildcards.case, wildcards.phi, int(wildcards.seed))
    if key not in SIM_INDEX:
        raise ValueError(f"run case={key[0]} phi={key[1]} seed={key[2]} is not in the campaign")
    return SIM_INDEX[key]


def sim_radius_input(wildcards):
    """{'radii': psd file} for polydisperse/equivalent cases, {} otherwise."""
    job = sim_job(wildcards)
    src = _campaign.radius_source(job.case, job.n_particles, PSD_N)
    return {"radii": src["file"]} if "file" in src else {}


def sim_params(wildcards):
    """Every value the command uses (params changes trigger reruns)."""
    job = sim_job(wildcards)
    src = _campaign.radius_source(job.case, job.n_particles, PSD_N)
    radius_args = src.get("args") or f"--radii {src['file']}"
    return {
        "radius_args": radius_args,
        "n_particles": job.n_particles,
        "strain": job.strain,
        "transient": job.transient,
        "sample_interval": SIM["sample_interval"],
        "snapshots": SIM["snapshots"],
        "checkpoint_every": SIM["checkpoint_every"],
        "model_args": _campaign.model_args(SIM["model"]),
    }


def sim_resources(wildcards, attempt):
    """Scheduler requests from N and strain (campaign.estimate_resources), doubled per retry."""
    job = sim_job(wildcards)
    res = _campaign.estimate_resources(job.n_particles, job.strain, SIM["cost"], SIM["threads"])
    return {k: v * attempt for k, v in res.items()}


rule simulate:
    """One LF-DEM run of the campaign (polysusp simulate); resumes from its checkpoint."""
    input:
        unpack(sim_radius_input),
        src=package_sources("sim", "psd", "errors", "cli"),
    output:
        ensure("results/runs/case~{case}/phi~{phi}/seed~{seed}.nc", non_empty=True),
    params:
        run=sim_params,
    log:
        "results/logs/simulate/case~{case}/phi~{phi}/seed~{seed}.log",
    benchmark:
        "results/benchmarks/simulate/case~{case}/phi~{phi}/seed~{seed}.tsv"
    wildcard_constraints:
        case=_campaign.CASE_PATTERN,
        phi=r"\d\.\d\d",
        seed=r"\d+",
    threads: SIM["threads"]
    resources:
        runtime=lambda wc, attempt: sim_resources(wc, attempt)["runtime"],
        mem_mb=lambda wc, attempt: sim_resources(wc, attempt)["mem_mb"],
    shell:
        "polysusp simulate {params.run[radius_args]} --phi {wildcards.phi}"
        " --seed {wildcards.seed} --strain {params.run[strain]}"
        " --transient {params.run[transient]} --sample-interval {params.run[sample_interval]}"
        " --snapshots {params.run[snapshots]} --threads {threads} {params.run[model_args]}"
        " --checkpoint-every {params.run[checkpoint_every]} --resume -o {output} > {log} 2>&1"


rule runs:
    """Every run file of the campaign."""
    input:
        RUN_FILES,
