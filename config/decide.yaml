# Decide tier: the runs that decide the paper's central claims, each group naming the claims
# it serves (target claim_<key>: `snakemake -j2 claim_zeta_min_d2 --configfile config/decide.yaml`
# runs exactly those runs and writes results/claims/zeta_min_d2.csv). Applied on top of
# config/config.yaml. Every point a verdict at phi >= 0.58 rests on has three seeds or more
# (polysusp.stats: their scatter is the error). Near-monodisperse cases (mono, alpha <= 0.10,
# delta 1.5) run at N = 1000 as in the paper: at N = 200 and 400 about a third of them order
# into layers; at N = 1000 about half still do (mono: 3 of its first 8 runs at phi >= 0.58,
# 18 of 30 at 0.55; docs/measurements.md). A layered run is left out of its
# point's mean (polysusp.analysis.aggregate.averaged_seeds), so the near-monodisperse points at
# phi >= 0.58 have a fourth seed, and the mono reference at phi 0.6 seven. The reductions at phi = 0.6 set N = 200
# polydisperse runs against that N = 1000 reference; the finite-size group (the central cases at
# N = 400) measures how far N moves them. Claims of equality are decided at phi = 0.55,
# where the paper states them too ("for all volume fractions studied") and fluctuations are
# smaller. The predicted-phi_m claims test the map at nodes placed on the equivalent
# bidisperse systems of the sampled size distributions (delta, zeta of results/psd). Its
# measured cost and verdicts: README, "Tiers".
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
      n_particles: 1000
      phi: [0.60]
      seeds: [1, 2, 3, 4, 5, 6, 7]   # half layer here: seven for three disordered
      strain: 2.0              # the scatter of the seeds is the error, 1 strain a seed
      claims: &mono_claims [reduction_min_d4, minimum_deepens, phi_m_mono,
                            phi_m_rises, reduction_normal_a0.20,
                            reduction_lognormal_a0.30, lognormal_below_normal,
                            predicted_phi_m_normal_a0.20, predicted_phi_m_lognormal_a0.30]
    - name: mono_curve         # the rest of the monodisperse Maron-Pierce curve
      mono: true
      n_particles: 1000
      phi: [0.58]
      seeds: [1, 2, 3, 4]
      claims: &curve_claims [phi_m_mono, phi_m_rises, predicted_phi_m_normal_a0.20,
                             predicted_phi_m_lognormal_a0.30]
    - name: mono_dilute
      mono: true
      n_particles: 1000
      phi: [0.45, 0.50, 0.54]
      seeds: [1]
      claims: *curve_claims
    - name: zeta_ends_d2       # the grid's ends: the minimum lies inside (0.35, 0.85); six
      bidisperse: {delta: [2], zeta: [0.35, 0.85]}
      phi: [0.60]              # seeds, as with three the Student tails of their redrawn
      seeds: [1, 2, 3, 4, 5, 6]  # values reach below the bottom in 2 % of the draws
      claims: [zeta_min_d2, minimum_deepens]
    - name: zeta_ends_d4
      bidisperse: {delta: [4], zeta: [0.35, 0.85]}
      phi: [0.60]
      seeds: [1, 2, 3, 4, 5, 6]
      claims: [zeta_min_d4, reduction_min_d4, minimum_deepens]
    - name: zeta_minimum_d2    # position of the minimum to the paper's 0.05: eta_r is flat
      bidisperse: {delta: [2], zeta: [0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75]}
      phi: [0.60]              # within 3 % from 0.45 to 0.70, so the vertex needs about 3 %
      seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]  # per point: 12 runs of 10 % scatter
      claims: [zeta_min_d2, minimum_deepens]
    - name: zeta_minimum_d4    # and its depth; a run of delta 4 scatters 2-3x more than one of
      bidisperse: {delta: [4], zeta: [0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75]}
      phi: [0.60]              # delta 2 (its box holds 6-15 large spheres at zeta >= 0.6)
      seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
      claims: [zeta_min_d4, reduction_min_d4, minimum_deepens, finite_size_bi_d4_z0.65_N1000]
    - name: phi_m              # Maron-Pierce phi_m of delta = 2, 3 at zeta = 0.65
      bidisperse: {delta: [2, 3], zeta: [0.65]}
      phi: [0.58, 0.60]
      claims: &phi_m_claims [phi_m_rises, collapse, predicted_phi_m_normal_a0.20,
                             predicted_phi_m_lognormal_a0.30, finite_size_bi_d2_z0.65_N400]
    - name: phi_m_dilute_d2    # delta 2 lies on its curve (residuals below 0.07, 2-3 % a
      bidisperse: {delta: [2], zeta: [0.65]}  # point); with fewer than 3 seeds its points
      phi: [0.45, 0.50, 0.54]  # have too few independent samples to enter the collapse
      claims: *phi_m_claims
    - name: phi_m_dilute_d3    # delta 3 bends off its curve (+0.26 at phi 0.45) and its seeds
      bidisperse: {delta: [3], zeta: [0.65]}  # scatter by 15-20 %: with delta 4's curve
      phi: [0.45, 0.50, 0.54]  # these points carry most of the collapse's error
      seeds: [1, 2, 3, 4, 5]
      claims: *phi_m_claims
    - name: phi_m_d4           # delta 4's whole curve at N = 1000 (the curve of the system,
      bidisperse: {delta: [4], zeta: [0.65]}  # polysusp.analysis.select.curve_of): a box of
      n_particles: 1000        # 230 holds 7 large spheres and its runs scatter by 25-30 %, 2-8 %
      phi: [0.45, 0.50, 0.54, 0.58, 0.60]  # at N = 1000 for 5x the CPU, the same means
      seeds: [1, 2, 3]
      claims: [phi_m_rises, collapse, predicted_phi_m_normal_a0.20,
               predicted_phi_m_lognormal_a0.30, finite_size_bi_d4_z0.65_N1000]
    - name: reductions         # the polydisperse reductions from mono at phi = 0.6
      normal: {alpha: [0.20]}
      lognormal: {alpha: [0.30]}
      phi: [0.60]
      claims: [reduction_normal_a0.20, reduction_lognormal_a0.30, lognormal_below_normal,
               predicted_phi_m_normal_a0.20, predicted_phi_m_lognormal_a0.30, collapse,
               finite_size_normal_a0.20_N400, finite_size_lognormal_a0.30_N400]
    - name: finite_size        # the central cases at 2N (claims finite_size_<case>_N400)
      normal: {alpha: [0.20]}
      lognormal: {alpha: [0.30]}
      bidisperse: {delta: [2], zeta: [0.65]}
      n_particles: 400
      phi: [0.60]
      claims: [finite_size_normal_a0.20_N400, finite_size_lognormal_a0.30_N400,
               finite_size_bi_d2_z0.65_N400]
    - name: small_alpha        # alpha <= 0.1 equal to mono
      normal: {alpha: [0.05, 0.10]}
      lognormal: {alpha: [0.05, 0.10]}
      phi: [0.55]
      n_particles: 1000
      seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]  # half layer here: 5-9 disordered
      claims: &small_alpha_claims [equal_mono_normal_a0.05, equal_mono_normal_a0.10,
                                   equal_mono_lognormal_a0.05, equal_mono_lognormal_a0.10]
    - name: small_alpha_mono   # their reference: two thirds of mono runs layer here; a
      mono: true               # point of the monodisperse curve too
      phi: [0.55]
      n_particles: 1000
      seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22,
              23, 24, 25, 26, 27, 28, 29, 30]
      claims: [equal_mono_normal_a0.05, equal_mono_normal_a0.10, equal_mono_lognormal_a0.05,
               equal_mono_lognormal_a0.10, phi_m_mono, phi_m_rises,
               predicted_phi_m_normal_a0.20, predicted_phi_m_lognormal_a0.30]
    - name: equivalents        # polydisperse equal to its equivalent bidisperse system, at
      normal: {alpha: [0.20]}  # N = 400: at N = 200 the log-normal 0.3 sample ran 10 % above
      lognormal: {alpha: [0.30]}  # N = 400, its equivalent 2 % (docs/measurements.md)
      equivalent: true
      n_particles: 400
      phi: [0.55]
      seeds: [1, 2, 3, 4, 5, 6, 7, 8]
      target_error: 0.04
      max_strain: 12.0
      claims: [equivalent_normal_a0.20_N400_eta_r, equivalent_lognormal_a0.30_N400_eta_r,
               equivalent_normal_a0.20_N400_N2, equivalent_lognormal_a0.30_N400_N2,
               equivalent_normal_a0.20_N400_Pi, equivalent_lognormal_a0.30_N400_Pi]
    - name: predicted          # the polydisperse phi_m curves the predictions are tested on
      normal: {alpha: [0.20]}  # (and figure 7's collapse)
      lognormal: {alpha: [0.30]}
      phi: [0.58]
      claims: &poly_curve_claims [predicted_phi_m_normal_a0.20, predicted_phi_m_lognormal_a0.30,
                                  collapse]
    - name: predicted_dilute   # three seeds: their fitted phi_m moves by 0.0006 and 0.0002
      normal: {alpha: [0.20]}  # from 3 to 10 (errors 0.0006 and 0.0003, set by the dense
      lognormal: {alpha: [0.30]}  # points); with one seed the normal one moved by 0.0015
      phi: [0.45, 0.50, 0.54]
      claims: *poly_curve_claims
    - name: predicted_node_d1.75   # map node at the equivalent of lognormal_a0.30's sample
      bidisperse: {delta: [1.75], zeta: [0.74]}
      phi: [0.58]
      claims: &predicted_claims [predicted_phi_m_normal_a0.20, predicted_phi_m_lognormal_a0.30]
    - name: predicted_node_d1.75_dilute
      bidisperse: {delta: [1.75], zeta: [0.74]}
      phi: [0.45, 0.50, 0.54]
      seeds: [1]
      claims: *predicted_claims
    - name: predicted_node_d1.5    # map node at the equivalent of normal_a0.20's sample
      bidisperse: {delta: [1.5], zeta: [0.78]}
      n_particles: 1000        # delta 1.5: near-monodisperse
      phi: [0.58]
      seeds: [1, 2, 3, 4]
      claims: *predicted_claims
    - name: predicted_node_d1.5_dilute
      bidisperse: {delta: [1.5], zeta: [0.78]}
      n_particles: 1000
      phi: [0.45, 0.50, 0.54]
      seeds: [1]
      claims: *predicted_claims
  claims: {deltas: [2, 4]}
