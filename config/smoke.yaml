# Smoke tier: the whole DAG in a few minutes on 2 cores (CI, end-to-end test).
# Applied on top of config/config.yaml: snakemake -j2 --configfile config/smoke.yaml
tier: smoke

psd:
  candidates: 500            # fewer candidates; same distributions, windows and bins
  cases:
    normal: [0.10, 0.20]
    lognormal: [0.20, 0.30]

# Figures: same options as the default tier; panels without smoke data carry a note.
figures:
  poly_rheology:
    phi_min: 0.4
  bidisperse_rheology:
    phi_min: 0.4

paper:
  check_captions: true

# Tiny runs: N = 50 (60-70 for bi_d2_z0.15/0.35, raised automatically so that the box holds
# 4 largest radii), 0.5 strain, 1 seed, delta = 2 only (delta 3 and 4 need N >= 110-540);
# every dataset, fit and claim row exists (rows without data are `not run`). 28 runs of a few
# CPU seconds each; wall time: README "Tiers" (measurements: docs/measurements.md).
simulation:
  n_particles: 50
  strain: 0.5
  transient: 0.1
  seeds: [1]
  snapshots: 1
  checkpoint_every: 60.0

campaign:
  groups:
    - name: eta_vs_zeta
      mono: true
      bidisperse: {delta: [2], zeta: [0.15, 0.35, 0.50, 0.65, 0.85]}
      phi: [0.60]
    - name: bidisperse_phi
      mono: true
      bidisperse: {delta: [2], zeta: [0.35, 0.65]}
      phi: [0.55]
    - name: collapse
      mono: true
      bidisperse: {delta: [2], zeta: [0.65]}
      phi: [0.45, 0.50, 0.55, 0.60]
    - name: polydisperse
      normal: {alpha: [0.10, 0.20]}
      lognormal: {alpha: [0.30]}
      equivalent: true
      phi: [0.55, 0.60]
    - name: polydisperse_collapse
      normal: {alpha: [0.20]}
      lognormal: {alpha: [0.30]}
      phi: [0.50]
    - name: finite_size
      normal: {alpha: [0.20]}
      n_particles: 100
      phi: [0.60]
  claims: {deltas: [2]}
