# Default tier: what plain `snakemake -j2` runs. Keys and defaults: workflow/schemas/config.schema.yaml.
# config/smoke.yaml and config/paper.yaml are applied on top of this file (--configfile).
tier: default

# Size distributions (polysusp.psd): as in the paper (cheap, about 1 s per case).
psd:
  n_particles: 1000          # particles per case without an _N suffix
  candidates: 10000          # candidate samples per case, best fit kept
  seed: 2018                 # base seed, per-case seeds derived from it and the case name
  resolution: 0.01           # radii rounded to this [<a>]
  max_size_ratio: 4.0        # a_max/a_min of the truncation window
  max_truncated_mass: 0.02   # refuse an alpha whose window cuts more than this probability
  equivalent_from: analytic  # equivalent bidisperse from analytic alpha, S (paper) or the sample
  cases:
    normal: [0.05, 0.10, 0.15, 0.20]
    lognormal: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]
  table_alphas: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]
  pdf_alphas:
    normal: [0.05, 0.10, 0.15, 0.20]
    lognormal: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]
  hist_alpha: 0.2

# Paper figures (polysusp.figures; workflow/rules/figures.smk). A figure whose data the tier
# lacks is drawn from what exists, with a note on the figure.
figures:
  illustration:              # figure 1: slices of a polydisperse run and its equivalent
    family: normal
    alpha: 0.2
    phi: 0.6
    seed: null               # null: the smallest seed that both runs have
    snapshot: -1             # last snapshot of the run file
  eta_zeta:                  # figure 2
    deltas: [2, 3, 4]
    phi: 0.6
  bidisperse_rheology:       # figure 3
    delta: 3
    phis: null               # null: every simulated phi >= phi_min
    phi_min: 0.5
    min_zetas: 2             # a phi needs at least this many zeta values to be drawn
  pair_distribution:         # figure 4
    delta: 2
    zetas: [0.15, 0.35, 0.5, 0.65, 0.85]
    vmax: null               # null: shared scale up to the largest 99.5th percentile
  collapse:                  # figure 5
    deltas: [2, 3, 4]
    zeta: 0.65
    with_mono: true
  collapse_poly:             # figure 7
    deltas: [2, 3, 4]
    zeta: 0.65
    families: [normal, lognormal]
  poly_rheology:             # figure 9
    phis: null
    phi_min: 0.5
    with_mono: true
  particle_stress:           # figure 10
    quantity: stress_hyd_xy  # or eta_hyd (contribution to eta_r)
    bin_width: 0.05          # [<a>]

# Manuscript (workflow/rules/paper.smk): `snakemake -j2 paper` -> results/paper/paper.pdf.
paper:
  source: paper/paper.typ    # Typst, compiled by the typst package (pip); no TeX needed
  check_captions: true       # the PDF's text (pypdf) must contain every caption

# Simulations (polysusp simulate) and the campaign grid (polysusp.analysis.campaign).
# Default tier: what at most an hour and a half on 2 cores can decide, and every figure drawn from it
# (fewer zeta and alpha values than the paper; the decide tier, config/decide.yaml, has the
# rest). N = 200 and 4 strain (1 discarded), 1 seed; 3 seeds at phi 0.58-0.6 where a verdict
# rests on the point (polysusp.stats: one run there can sit in one long-lived state) and at
# the dilute points of the phi_m fits (a wide mixture's one run underestimates its error). The
# monodisperse runs at N = 400 with 3 seeds or more: at N = 400 about a third of them order
# into layers, and a layered run leaves its point's mean (README, "Layering"); N = 1000 costs
# 3-9x more and still layers at phi >= 0.58 (docs/measurements.md). The phi_m map of
# `polysusp predict` comes from mono and delta 2, 3, 4 at zeta 0.65; its near-monodisperse
# nodes (delta 1.5) are the decide tier's. Runs at phi <= 0.54 go on past 4 strain until their
# error is decidable (at least 8 independent samples, at most 8 strain).
# Wall time and core-hours: README "Tiers"; each measurement with its command, commit and
# machine: docs/measurements.md. The scheduler cost model below is fitted to measured
# default-tier runs (benchmarks/fit_cost_model.py): it bounds the median phi = 0.6 run and
# overestimates dilute ones (`polysusp campaign config/config.yaml` prints it).
simulation:
  n_particles: 200           # default N (raised per bidisperse case where the box is too small)
  strain: 4.0                # run length [strain] (paper 30)
  transient: 1.0             # discarded start [strain] (paper 2)
  sample_interval: 0.01      # strain between stress samples
  seeds: [1]                 # one initial configuration per (case, phi)
  snapshots: 2               # configurations stored per run file
  threads: 1                 # one core per run; -j2 runs two at once
  # model: not set, so the schema's defaults apply (those of polysusp.sim.params.ModelParams:
  # mu = 0.2 as in the paper); kn from polysusp simulate's phi-dependent rule
  # (sim.stiffness.initial_stiffness), raised during the transient
  cost:                      # measured CPU cost per particle-step and steps per strain
    overhead_s: 10.0
    seconds_per_particle_step: 2.1e-5
    steps_per_strain: 7300.0

campaign:
  groups:
    - name: mono_reference   # the reference of every reduction and of phi_m
      mono: true
      n_particles: 400
      phi: [0.60]
      seeds: [1, 2, 3, 4]    # a layered run leaves the mean: 4 seeds keep 3 if one layers
      strain: 3.0            # the scatter of the seeds is the error, not each run's length
    - name: mono_curve       # the rest of the monodisperse curve (Maron-Pierce, collapse)
      mono: true
      n_particles: 400
      phi: [0.58]
      seeds: [1, 2, 3]       # seed 1 layers (S_y 8.5): two disordered seeds left
    - name: mono_dilute
      mono: true
      n_particles: 400
      phi: [0.45, 0.50, 0.54]
      seeds: [1, 2, 3]       # as mono_curve (at 0.50 seeds 1 and 2 layer, S_y 7.4, 8.8)
      target_error: 0.05
      max_strain: 8.0
    - name: decisions        # phi_m rising with delta, the collapse, the delta = 4 minimum
      bidisperse: {delta: [2, 3, 4], zeta: [0.65]}
      phi: [0.60]
      seeds: [1, 2, 3]
    - name: decisions_d4_minimum
      bidisperse: {delta: [4], zeta: [0.35, 0.50]}
      phi: [0.60]
      seeds: [1, 2, 3, 4]    # seed 2 of zeta 0.35 layers (S_y 7.8): 4 keep 3
    - name: collapse         # eta_r vs phi and phi/phi_m at zeta = 0.65 (with the two above)
      bidisperse: {delta: [2, 3, 4], zeta: [0.65]}
      phi: [0.58]
      seeds: [1, 2, 3]       # with one seed phi_m rising with delta fell just short
    - name: collapse_dilute
      bidisperse: {delta: [2, 3, 4], zeta: [0.65]}
      phi: [0.45, 0.50, 0.54]
      seeds: [1, 2, 3]       # one wide-mixture run's own error is 1.2-3x below the scatter of
      target_error: 0.05     # seeds at N = 200-230 (docs/simulator.md, "Error bars"): the
      max_strain: 8.0        # seeds' scatter is the error of the phi_m fits
    - name: eta_vs_zeta      # the rest of eta_r vs zeta at phi = 0.6 (figure 2)
      bidisperse: {delta: [2, 3], zeta: [0.15, 0.35, 0.50, 0.85]}
      phi: [0.60]
      strain: 3.0
    - name: eta_vs_zeta_d4
      bidisperse: {delta: [4], zeta: [0.85]}
      phi: [0.60]
      strain: 3.0
    - name: bidisperse_phi   # eta_r, N1, N2, Pi vs zeta at three phi, delta = 3 (figure 3)
      bidisperse: {delta: [3], zeta: [0.15, 0.35, 0.50, 0.85]}
      phi: [0.54, 0.58]
    - name: reductions       # the polydisperse reductions from mono at phi = 0.6
      normal: {alpha: [0.20]}
      lognormal: {alpha: [0.30]}
      phi: [0.60]
      seeds: [1, 2, 3]
    - name: polydisperse     # rheology vs alpha with the equivalent bidisperse systems
      normal: {alpha: [0.20]}
      lognormal: {alpha: [0.20, 0.30]}
      equivalent: true
      phi: [0.60]
    - name: polydisperse_collapse   # two more phi for the polydisperse phi_m fits (figure 7)
      normal: {alpha: [0.20]}
      lognormal: {alpha: [0.20, 0.30]}
      phi: [0.58]
    - name: polydisperse_dilute
      normal: {alpha: [0.20]}
      lognormal: {alpha: [0.20, 0.30]}
      phi: [0.50]
      seeds: [1, 2, 3]       # as collapse_dilute (normal 0.2: 1.7x)
      target_error: 0.05
      max_strain: 8.0
  particle_stress: {phi: 0.60}          # per-particle stress figure
  pair_distribution: {delta: 2, phi: 0.60}
  fit_min_points: 3
  claims: {phi: 0.60, deltas: [2, 3, 4], collapse_tolerance: 0.15}
