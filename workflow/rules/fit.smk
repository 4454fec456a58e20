# Fit stage: Maron-Pierce phi_m per case and the paper-statement checks.
# Logic: polysusp.analysis.fitting, polysusp.analysis.claims.
# (snakemake --lint asks for conda/containers: none are reachable here, see docs/design.md.)
import yaml

from polysusp.analysis.campaign import claim_keys
from polysusp.predict.validate import prediction_key_case

CLAIMS = config["campaign"]["claims"]
# Where a claim this tier leaves undecided is planned (claims.csv column planned_in): the
# claims the decide tier's campaign names, each with its target claim_<key>.
with open(REPO / "config" / "decide.yaml") as _f:
    CLAIM_PLANS = {"decide tier": claim_keys(yaml.safe_load(_f))}


rule fit_maron_pierce:
    """Weighted Maron-Pierce fits per case (+ N2, Pi) and the collapse spread."""
    input:
        rheology=RHEOLOGY,
        src=package_sources("analysis"),
    output:
        nc=ensure(MARON_PIERCE, non_empty=True),
        csv=ensure("results/fits/maron_pierce.csv", non_empty=True),
    log:
        "results/logs/fit/maron_pierce.log",
    localrule: True
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        min_points=config["campaign"]["fit_min_points"],
    script:
        "../scripts/fit_maron_pierce.py"


rule claims_table:
    """The paper's statements as numbers: results/tables/claims.csv and .tex (with one row
    per polydisperse case testing its phi_m predicted from the size distribution)."""
    input:
        rheology=RHEOLOGY,
        fits=MARON_PIERCE,
        predicted="results/fits/phi_m_predicted.csv",
        src=package_sources("analysis", "predict"),
    output:
        csv=ensure("results/tables/claims.csv", non_empty=True),
        tex=ensure("results/tables/claims.tex", non_empty=True),
    log:
        "results/logs/fit/claims.log",
    localrule: True
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        phi=CLAIMS["phi"],
        deltas=CLAIMS["deltas"],
        collapse_tolerance=CLAIMS["collapse_tolerance"],
        plans=CLAIM_PLANS,
    script:
        "../scripts/claims_table.py"


def claim_radii(wildcards):
    """Input function of rule claim_row: the sampled radii of the case a prediction claim
    (predicted_phi_m_<case>) tests (PREDICT_CASES, predict.smk), else nothing."""
    from polysusp.errors import UserError

    case = prediction_key_case(wildcards.key)
    if case is None:
        return []
    if case not in PREDICT_CASES:
        raise UserError(f"claim {wildcards.key}: {case} is not a polydisperse case of the "
                        "campaign")
    return [PREDICT_CASES[case]]


rule claim_row:
    """One claim on exactly the runs of the groups that name it (campaign group key claims):
    results/claims/{key}.csv and .tex; target claim_<key>."""
    input:
        runs=CAMPAIGN.claim_files,
        radii=config_guarded(claim_radii),
        src=package_sources("analysis", "predict", "psd"),
    output:
        csv=ensure("results/claims/{key}.csv", non_empty=True),
        tex=ensure("results/claims/{key}.tex", non_empty=True),
    wildcard_constraints:
        key=r"[A-Za-z0-9_.]+",
    log:
        "results/logs/fit/claim_{key}.log",
    localrule: True
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        phi=CLAIMS["phi"],
        deltas=CLAIMS["deltas"],
        collapse_tolerance=CLAIMS["collapse_tolerance"],
        min_points=config["campaign"]["fit_min_points"],
        plans=CLAIM_PLANS,
    script:
        "../scripts/claim_row.py"


for _key in claim_keys(config):

    rule:
        name:
            f"claim_{_key}"
        input:
            f"results/claims/{_key}.csv",
        localrule: True


ALL_TARGETS.extend(
    [
        MARON_PIERCE,
        "results/fits/maron_pierce.csv",
        "results/tables/claims.csv",
        "results/tables/claims.tex",
    ]
)
