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
