# Figures 1-5, 7, 9, 10 of the paper, one rule (= one named target) each; figures 6 and 8 are
# in psd.smk. Each rule calls polysusp.figures.<module>.make() through scripts/figure.py; the
# options come from the `figures` section of the config. A figure whose data the tier lacks
# is drawn from what exists and carries a note saying so.
from polysusp.analysis.campaign import expand_campaign as _fig_expand_campaign

FIG = config["figures"]
FIG_SRC = package_sources("figures")
RHEOLOGY = "results/datasets/rheology.nc"
PARTICLE_STRESS = "results/datasets/particle_stress.nc"
PAIR_DISTRIBUTION = "results/datasets/pair_distribution.nc"
MARON_PIERCE = "results/fits/maron_pierce.nc"


def fig_outputs(name):
    """PDF and PNG of one figure; the PNG goes into the report with its caption."""
    return {
        "pdf": f"results/figures/{name}.pdf",
        "png": report(
            f"results/figures/{name}.png",
            caption=f"../report/fig_{name}.rst",
            category="Figures",
            labels={"figure": FIGURE_NUMBERS[name]},
        ),
    }


FIGURE_NUMBERS = {
    "illustration": "1",
    "eta_zeta": "2",
    "bidisperse_rheology": "3",
    "pair_distribution": "4",
    "collapse": "5",
    "collapse_poly": "7",
    "poly_rheology": "9",
    "particle_stress": "10",
}


def illustration_choice():
    """The two run files of figure 1 (polysusp.figures.illustration.choose_runs)."""
    from polysusp.figures.illustration import choose_runs

    runs = [(j.case, j.phi, j.seed) for j in _fig_expand_campaign(config)]
    opt = FIG["illustration"]
    return choose_runs(runs, opt["family"], opt["alpha"], opt["phi"], opt.get("seed"))


def illustration_run(kind):
    def path(wildcards):
        case, phi, seed = illustration_choice()[kind]
        return f"results/runs/case~{case}/phi~{phi:.2f}/seed~{seed}.nc"

    return path


rule fig_illustration:
    """Figure 1: slice of a normal suspension beside its equivalent bidisperse suspension."""
    input:
        run_poly=illustration_run("poly"),
        run_eqbi=illustration_run("eqbi"),
        src=FIG_SRC,
    output:
        **fig_outputs("illustration"),
    params:
        module="illustration",
        options=lambda w: {
            "snapshot": FIG["illustration"]["snapshot"],
            "labels": list(illustration_choice()["labels"]),
            "notes": illustration_choice()["notes"],
        },
    log:
        "results/logs/figures/illustration.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figure.py"


rule fig_eta_zeta:
    """Figure 2: eta_r (log) against zeta for each delta at one phi."""
    input:
        rheology=RHEOLOGY,
        src=FIG_SRC,
    output:
        **fig_outputs("eta_zeta"),
    params:
        module="eta_zeta",
        options=FIG["eta_zeta"],
    log:
        "results/logs/figures/eta_zeta.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figure.py"


rule fig_bidisperse_rheology:
    """Figure 3: eta_r, N1, N2, Pi against zeta at several phi for one delta."""
    input:
        rheology=RHEOLOGY,
        src=FIG_SRC,
    output:
        **fig_outputs("bidisperse_rheology"),
    params:
        module="bidisperse_rheology",
        options=FIG["bidisperse_rheology"],
    log:
        "results/logs/figures/bidisperse_rheology.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figure.py"


rule fig_pair_distribution:
    """Figure 4: g_ss, g_ls, g_ll in the flow-gradient plane, 3 x 5 grid over zeta."""
    input:
        pair_distribution=PAIR_DISTRIBUTION,
        src=FIG_SRC,
    output:
        **fig_outputs("pair_distribution"),
    params:
        module="pair_distribution",
        options=FIG["pair_distribution"],
    log:
        "results/logs/figures/pair_distribution.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figure.py"


rule fig_collapse:
    """Figure 5: eta_r against phi and against phi/phi_m with the Maron-Pierce curve."""
    input:
        rheology=RHEOLOGY,
        fits=MARON_PIERCE,
        src=FIG_SRC,
    output:
        **fig_outputs("collapse"),
    params:
        module="collapse",
        options=FIG["collapse"],
    log:
        "results/logs/figures/collapse.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figure.py"


rule fig_collapse_poly:
    """Figure 7: the collapse with the normal and log-normal suspensions added."""
    input:
        rheology=RHEOLOGY,
        fits=MARON_PIERCE,
        src=FIG_SRC,
    output:
        **fig_outputs("collapse_poly"),
    params:
        module="collapse_poly",
        options=FIG["collapse_poly"],
    log:
        "results/logs/figures/collapse_poly.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figure.py"


rule fig_poly_rheology:
    """Figure 9: eta_r, N1, N2, Pi against alpha, polydisperse solid, equivalents dashed."""
    input:
        rheology=RHEOLOGY,
        src=FIG_SRC,
    output:
        **fig_outputs("poly_rheology"),
    params:
        module="poly_rheology",
        options=FIG["poly_rheology"],
    log:
        "results/logs/figures/poly_rheology.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figure.py"


rule fig_particle_stress:
    """Figure 10: per-particle hydrodynamic stress against radius, with the equivalents."""
    input:
        particle_stress=PARTICLE_STRESS,
        src=FIG_SRC,
    output:
        **fig_outputs("particle_stress"),
    params:
        module="particle_stress",
        options=FIG["particle_stress"],
    log:
        "results/logs/figures/particle_stress.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figure.py"


FIGURE_RULES = [
    rules.fig_illustration,
    rules.fig_eta_zeta,
    rules.fig_bidisperse_rheology,
    rules.fig_pair_distribution,
    rules.fig_collapse,
    rules.fig_collapse_poly,
    rules.fig_poly_rheology,
    rules.fig_particle_stress,
]


rule figures:
    """Every figure of the paper (including the two size-distribution figures of psd.smk)."""
    input:
        [r.output for r in FIGURE_RULES],
        rules.fig_psd_pdf.output,
        rules.fig_psd_hist.output,


ALL_TARGETS.extend(sum([list(r.output) for r in FIGURE_RULES], []))
