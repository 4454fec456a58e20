# Decide tier: the runs that decide the paper's central claims, each group naming the claims
# it serves (target claim_<key>: `snakemake -j2 --configfile config/decide.yaml claim_zeta_min_d2`
# runs exactly those runs and writes results/claims/zeta_min_d2.csv). Applied on top of
# config/config.yaml. Every point a verdict at phi >= 0.58 rests on has at least three seeds
# (polysusp.stats: their scatter is the error). The monodisperse reference runs at N = 400 as
# in the default tier (at N = 200 one of three seeds orders into layers at phi 0.58 and 0.6).
# Claims of equality are decided at phi = 0.55, where the paper states them too ("for all
# volume fractions studied") and fluctuations are smaller; their near-monodisperse cases run
# at N = 400 (a log-normal alpha = 0.05 box of N = 400 still ordered at phi = 0.6,
# docs/measurements.md; the figures and the claims table flag a layered point). Its measured
# cost and verdicts: README, "Tiers".
tier: decide

simulation:
  n_particles: 200
  strain: 4.0
  transient: 1.0
  seeds: [1, 2, 3]

campaign:
  groups:
    - name: mono_reference     # the reference of every reduction, and the densest phi_m point
      mono: true
      n_particles: 400
      phi: [0.60]
      claims: [zeta_min_d2, zeta_min_d4, reduction_min_d4, phi_m_mono, phi_m_rises, collapse,
               reduction_normal_a0.20, reduction_lognormal_a0.30, lognormal_below_normal]
    - name: mono_curve         # the rest of the monodisperse Maron-Pierce curve
      mono: true
      n_particles: 400
      phi: [0.45, 0.50, 0.54, 0.58]
      claims: [phi_m_mono, phi_m_rises, collapse]
    - name: zeta_minimum       # position of the minimum to the paper's 0.05, and its depth
      bidisperse: {delta: [2, 4], zeta: [0.35, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75, 0.85]}
      phi: [0.60]
      claims: [zeta_min_d2, zeta_min_d4, reduction_min_d4]
    - name: phi_m              # Maron-Pierce phi_m of delta = 2, 3, 4 at zeta = 0.65
      bidisperse: {delta: [2, 3, 4], zeta: [0.65]}
      phi: [0.45, 0.50, 0.54, 0.58, 0.60]
      claims: [phi_m_mono, phi_m_rises, collapse]
    - name: reductions         # the polydisperse reductions from mono at phi = 0.6
      normal: {alpha: [0.20]}
      lognormal: {alpha: [0.30]}
      phi: [0.60]
      claims: [reduction_normal_a0.20, reduction_lognormal_a0.30, lognormal_below_normal]
    - name: small_alpha        # alpha <= 0.1 equal to mono; N = 400 against layering
      mono: true
      normal: {alpha: [0.05, 0.10]}
      lognormal: {alpha: [0.05, 0.10]}
      phi: [0.55]
      n_particles: 400
      seeds: [1, 2, 3, 4]
      target_error: 0.04
      max_strain: 12.0
      claims: [equal_mono_normal_a0.05, equal_mono_normal_a0.10, equal_mono_lognormal_a0.05,
               equal_mono_lognormal_a0.10]
    - name: equivalents        # polydisperse equal to its equivalent bidisperse system
      normal: {alpha: [0.20]}
      lognormal: {alpha: [0.30]}
      equivalent: true
      phi: [0.55]
      seeds: [1, 2, 3, 4]
      target_error: 0.04
      max_strain: 12.0
      claims: [equivalent_normal_a0.20_eta_r, equivalent_lognormal_a0.30_eta_r]
    - name: phi_m_map          # the phi_m map of `polysusp predict` (predicted-phi_m rows)
      bidisperse: {delta: [1.25, 1.5], zeta: [0.35, 0.65, 0.85]}
      n_particles: 400         # near-monodisperse: N = 400 as the monodisperse runs
      phi: [0.45, 0.50, 0.54]
      seeds: [1]
      target_error: 0.05       # to a decidable error (as the default tier's dilute runs)
      max_strain: 8.0
  claims: {deltas: [2, 4]}
