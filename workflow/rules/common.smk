# Configuration validation and helpers shared by all stages (no physics here).
#
# - The config is validated against workflow/schemas/config.schema.yaml; a wrong key or value
#   stops the run with one line naming the key, exit status 2. Defaults are filled in.
# - Preflight: what the config names and what the jobs to run need is checked before any job.
# - ALL_TARGETS: every stage appends its final outputs; `rule all` in the Snakefile collects them.
# - package_sources(*subpackages): the digest of the package's .py files (rule source_digest),
#   declared as input of the rules that call them (Snakemake does not track imported modules).
#   One digest file instead of ~40 sources per job: the scheduler stats every input of every
#   ready job at each of its passes (docs/measurements.md).
# - CAMPAIGN, SIM, SIM_JOBS, RUN_FILES (the simulation grid) and the dataset paths.
# - Size-distribution helpers (PSD_*, psd_*): case names and parameters of workflow/rules/psd.smk.
# A name used by more than one stage file is defined here, so that no stage file reads the
# globals of another (each refers to the rules of other files only as rules.<name>).
import sys
from pathlib import Path

from snakemake.utils import validate

from polysusp.case import POLY_CASE_PATTERN, POLY_FAMILIES, Case

REPO = Path(workflow.basedir)
SCHEMA = REPO / "workflow" / "schemas" / "config.schema.yaml"


# ------------------------------------------------------------------ configuration validation
def validate_config(config, schema_path=SCHEMA):
    """Validate and fill defaults; print one line (polysusp.config.config_error) and exit 2
    on the first error."""
    from polysusp.config import config_error, load_schema

    message = config_error(config, load_schema(schema_path))
    if message is None:
        try:
            validate(config, str(schema_path), set_default=True)
        except Exception as exc:  # not expected after the check above; keep it one line
            message = str(exc).strip().splitlines()[0]
    if message is not None:
        print(f"polysusp: config error: {message}", file=sys.stderr)
        sys.exit(2)


validate_config(config)

# ------------------------------------------------------------------ preflight (polysusp.preflight)
# Fail in the first seconds, not in the last job: files named in the config now; packages,
# commands and a writable results/ for the jobs that will run once the DAG is known (onstart,
# before any job; not on --dry-run). One line, exit status 2.
from polysusp import preflight


def preflight_exit(problems):
    if problems:
        print(preflight.message(problems), file=sys.stderr)
        sys.exit(2)


preflight_exit(preflight.config_problems(config, REPO))


onstart:
    preflight_exit(
        preflight.job_problems({j.rule.name for j in workflow.dag.needrun_jobs()}, config)
    )

# ------------------------------------------------------------------ shared helpers
ALL_TARGETS = []


def config_checked(function, *args):
    """``function(*args)``; a UserError it raises (a config that cannot make what is asked)
    ends the run with one 'polysusp: config error' line and exit status 2, not a traceback."""
    from polysusp.errors import UserError

    try:
        return function(*args)
    except UserError as exc:
        print(f"polysusp: config error: {exc}", file=sys.stderr)
        sys.exit(2)


def config_guarded(input_function):
    """Wrap an input function with :func:`config_checked`, for errors found only when its
    output is asked for (instead of Snakemake's InputFunctionException traceback). SystemExit
    is not an Exception, so Snakemake lets it through."""

    def guarded(wildcards=None):
        return config_checked(input_function, wildcards)

    return guarded


def source_files(*subpackages):
    """Absolute paths of the .py files of polysusp subpackages (or modules) named, and of
    the case grammar (polysusp/case.py) that every stage uses; ``analysis`` brings the
    time-series statistics (polysusp/stats.py) it is built on."""
    src = REPO / "src" / "polysusp"
    files = []
    lower = ("stats",) if "analysis" in subpackages else ()
    for name in (*subpackages, *lower, "case"):
        path = src / name
        if path.is_dir():
            files += sorted(str(p) for p in path.glob("*.py"))
        else:
            files.append(str(path.with_suffix(".py")))
    return list(dict.fromkeys(files))


def package_sources(*subpackages):
    """``[path]`` of the digest of :func:`source_files` (``results/sources/<names>.sha256``,
    names joined by ``+``, ``/`` spelled ``.``): it is rewritten, and the rules that declare it
    rerun, whenever one of those files is newer than it."""
    names = "+".join(name.replace("/", ".") for name in subpackages)
    return [f"results/sources/{names}.sha256"]


rule source_digest:
    input:
        lambda wc: source_files(*(n.replace(".", "/") for n in wc.names.split("+"))),
    output:
        "results/sources/{names}.sha256",
    wildcard_constraints:
        names=r"[\w.+]+",
    localrule: True
    resources:
        mem_mb=200,
        runtime=1,
    run:
        from polysusp.files import write_digest

        write_digest(input, output[0], root=REPO)


# ------------------------------------------------------------------ campaign and datasets
# The simulation grid (config `simulation` + `campaign`) and every input/params/resources
# function of the simulate and aggregate rules: polysusp.analysis.campaign.CampaignRules.
from polysusp.analysis.campaign import CampaignRules

CAMPAIGN = config_checked(CampaignRules, config)
SIM = CAMPAIGN.sim
SIM_JOBS = CAMPAIGN.jobs
RUN_FILES = CAMPAIGN.run_files
# the datasets (docs/design.md "Datasets") and fits read by the later stages
RHEOLOGY = "results/datasets/rheology.nc"
PARTICLE_STRESS = "results/datasets/particle_stress.nc"
PAIR_DISTRIBUTION = "results/datasets/pair_distribution.nc"
ILLUSTRATION = "results/datasets/illustration.nc"
MARON_PIERCE = "results/fits/maron_pierce.nc"
# sources of the rules that draw figures, tables and the paper's snippets
FIG_SRC = package_sources("figures", "analysis")  # figures import analysis.select, .claims


# ------------------------------------------------------------------ size distributions (psd)
PSD = config["psd"]
FAMILIES = POLY_FAMILIES


def psd_cases():
    """Names of the polydisperse cases of the config (N = psd.n_particles), e.g. normal_a0.20."""
    return [case_name(f, a) for f in FAMILIES for a in PSD["cases"].get(f, [])]


def case_name(family, alpha):
    """Name of the polydisperse case of `family` and `alpha` at N = psd.n_particles."""
    return Case(family, alpha=alpha).name


def psd_case(wildcards):
    """The Case of the wildcard, its particle number filled in from psd.n_particles."""
    case = Case.parse(wildcards.case)
    return case, PSD["n_particles"] if case.n is None else case.n


def psd_case_seed(case):
    """Seed of the numpy Generator of one case, derived from psd.seed and the case name."""
    from polysusp.psd.cases import case_seed

    return case_seed(PSD["seed"], case)


def psd_sample_params(wildcards):
    """Arguments of polysusp.psd.sample_psd for the case named by the wildcard."""
    p, n = psd_case(wildcards)
    return {
        "case": wildcards.case,
        "family": p.family,
        "alpha": p.alpha,
        "n": n,
        "candidates": PSD["candidates"],
        "seed": psd_case_seed(wildcards.case),
        "resolution": PSD["resolution"],
        "max_size_ratio": PSD["max_size_ratio"],
        "max_truncated_mass": PSD["max_truncated_mass"],
    }


def psd_equivalent_params(wildcards):
    """Arguments of polysusp.psd.equivalent_case for the case named by the wildcard."""
    p, n = psd_case(wildcards)
    return {
        "case": p.as_equivalent().name,
        "family": p.family,
        "alpha": p.alpha,
        "n": n,
        "source": PSD["equivalent_from"],
    }


def psd_table2_samples():
    """Sampled cases that fill the 'sampled' columns of Table 2: {case: path}."""
    table = {round(a, 2) for a in PSD["table_alphas"]}
    return {
        case_name(f, a): f"results/psd/{case_name(f, a)}.nc"
        for f in FAMILIES
        for a in PSD["cases"].get(f, [])
        if round(a, 2) in table
    }
