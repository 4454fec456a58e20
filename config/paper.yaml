# Paper tier: the full campaign of Pednekar, Chun & Morris (2018).
# Applied on top of config/config.yaml (--configfile config/paper.yaml). Its cost (README
# "Tiers") calls for a cluster: README "Running on a SLURM cluster" (workflow/profiles/slurm).
tier: paper

psd:
  n_particles: 1000
  candidates: 10000
  cases:
    normal: [0.05, 0.10, 0.15, 0.20]
    lognormal: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]

# Figures and manuscript as in the paper (the defaults of config/config.yaml).
figures:
  illustration:
    family: normal
    alpha: 0.2
    phi: 0.6
  eta_zeta:
    deltas: [2, 3, 4]
    phi: 0.6
  pair_distribution:
    delta: 2
    zetas: [0.15, 0.35, 0.5, 0.65, 0.85]

paper:
  check_captions: true

# The paper's campaign: N = 1000, 30 strain (2 discarded), 2 seeds; N = 2000 repeats.
simulation:
  n_particles: 1000
  strain: 30.0
  transient: 2.0
  seeds: [1, 2]
  snapshots: 4

campaign:
  groups:
    - name: eta_vs_zeta      # Fig. eta_r vs zeta, phi = 0.6 (zeta 0 and 1: the mono run)
      mono: true
      bidisperse: {delta: [2, 3, 4], zeta: [0.15, 0.35, 0.50, 0.65, 0.85]}
      phi: [0.60]
    - name: bidisperse_phi   # Fig. eta_r, N1, N2, Pi vs zeta at several phi, delta = 3
      mono: true
      bidisperse: {delta: [3], zeta: [0.15, 0.35, 0.50, 0.65, 0.85]}
      phi: [0.54, 0.56, 0.58, 0.60]
    - name: collapse         # Fig. collapse: zeta = 0.65 and mono from phi = 0.4 to jamming
      mono: true
      bidisperse: {delta: [2, 3, 4], zeta: [0.65]}
      phi: [0.40, 0.45, 0.50, 0.54, 0.56, 0.58, 0.60]
    - name: collapse_dense   # beyond the monodisperse phi_m ~ 0.62 only wide mixtures flow
      bidisperse: {delta: [3, 4], zeta: [0.65]}
      phi: [0.62]
    - name: polydisperse     # Fig. poly rheology, with the equivalent bidisperse systems
      normal: {alpha: [0.05, 0.10, 0.15, 0.20]}
      lognormal: {alpha: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]}
      equivalent: true
      phi: [0.54, 0.56, 0.58, 0.60]
    - name: polydisperse_collapse   # lower phi for the phi_m fits of the polydisperse collapse
      normal: {alpha: [0.05, 0.10, 0.15, 0.20]}
      lognormal: {alpha: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]}
      phi: [0.40, 0.45, 0.50]
    - name: phi_m_map        # fills the (delta, zeta) plane for the phi_m map of `polysusp predict`
      bidisperse: {delta: [1.25, 1.5, 2, 3, 4], zeta: [0.15, 0.35, 0.50, 0.65, 0.85]}
      phi: [0.50, 0.54, 0.58]     # with phi = 0.6 of eta_vs_zeta: 3-4 phi per Maron-Pierce fit
    - name: finite_size      # the paper's N = 2000 check
      normal: {alpha: [0.20]}
      lognormal: {alpha: [0.20, 0.30]}
      n_particles: 2000
      phi: [0.56, 0.60]
  particle_stress: {phi: 0.60}
  pair_distribution: {delta: 2, phi: 0.60}
  claims: {phi: 0.60, deltas: [2, 3, 4]}
