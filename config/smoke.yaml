# Smoke tier: the whole DAG in a few minutes on 2 cores (CI, end-to-end test).
# Applied on top of config/config.yaml: snakemake -j2 --configfile config/smoke.yaml
tier: smoke

psd:
  candidates: 500            # fewer candidates; same distributions, windows and bins
  cases:
    normal: [0.10, 0.20]
    lognormal: [0.20, 0.30]
