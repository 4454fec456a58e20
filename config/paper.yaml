# Paper tier: the full campaign of Pednekar, Chun & Morris (2018).
# Applied on top of config/config.yaml: snakemake -j2 --configfile config/paper.yaml
tier: paper

psd:
  n_particles: 1000
  candidates: 10000
  cases:
    normal: [0.05, 0.10, 0.15, 0.20]
    lognormal: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]
