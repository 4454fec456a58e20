# Configuration of the polysusp workflow (config/config.yaml, smoke.yaml, paper.yaml).
# Validated in workflow/rules/common.smk with snakemake.utils.validate (defaults filled in).
# Each section is owned by one part of the project (docs/design.md); every key has a type,
# a description and a default. Unknown keys are errors where `additionalProperties: false`.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: polysusp workflow configuration
type: object
additionalProperties: false
required: [tier]
properties:
  tier:
    description: >-
      Name of the campaign size: smoke (CI, minutes), default (plain `snakemake -j2`),
      paper (the full campaign of the paper). Recorded in every dataset.
    type: string
    enum: [smoke, default, paper]
    default: default

  psd:
    description: Particle size distributions and equivalent bidisperse systems (polysusp.psd).
    type: object
    default: {}
    additionalProperties: false
    properties:
      n_particles:
        description: Particles per sampled case without an _N suffix in its name (paper 1000).
        type: integer
        minimum: 2
        default: 1000
      candidates:
        description: Candidate samples drawn per case; the best-fitting one is kept (paper 10^4).
        type: integer
        minimum: 1
        default: 10000
      seed:
        description: Base seed; each case's Generator seed is derived from it and the case name.
        type: integer
        minimum: 0
        default: 2018
      resolution:
        description: Radii are rounded to multiples of this [<a>] (paper 0.01).
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 0.01
      max_size_ratio:
        description: Largest a_max/a_min of a sample; sets the truncation window (paper 4).
        type: number
        exclusiveMinimum: 1
        default: 4.0
      max_truncated_mass:
        description: Largest probability the truncation window may cut; larger alpha is refused.
        type: number
        minimum: 0
        exclusiveMaximum: 1
        default: 0.02
      equivalent_from:
        description: >-
          Moments matched by the equivalent bidisperse system: analytic (alpha, S of the
          distribution, as in the paper) or sample (of the kept radius sample).
        type: string
        enum: [analytic, sample]
        default: analytic
      cases:
        description: Polydispersities sampled for each family (the polydisperse cases).
        type: object
        additionalProperties: false
        default: {normal: [0.05, 0.10, 0.15, 0.20], lognormal: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]}
        properties:
          normal:
            description: Values of alpha of the normal family (two decimals kept in case names).
            type: array
            items: {type: number, exclusiveMinimum: 0, maximum: 0.3}
            uniqueItems: true
            default: [0.05, 0.10, 0.15, 0.20]
          lognormal:
            description: Values of alpha of the log-normal family (two decimals kept in case names).
            type: array
            items: {type: number, exclusiveMinimum: 0, maximum: 0.35}
            uniqueItems: true
            default: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]
      table_alphas:
        description: Rows of Table 2 (analytic for both families; sampled where a case exists).
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
        minItems: 1
        uniqueItems: true
        default: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]
      pdf_alphas:
        description: Polydispersities drawn in the probability-density figure, per family.
        type: object
        additionalProperties: false
        default: {normal: [0.05, 0.10, 0.15, 0.20], lognormal: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]}
        properties:
          normal:
            description: Values of alpha of the normal curves.
            type: array
            items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
            default: [0.05, 0.10, 0.15, 0.20]
          lognormal:
            description: Values of alpha of the log-normal curves.
            type: array
            items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
            default: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30]
      hist_alpha:
        description: Polydispersity of the histogram figure (paper 0.2); sampled for both families.
        type: number
        exclusiveMinimum: 0
        maximum: 0.3
        default: 0.2

  simulation:
    description: LF-DEM simulation parameters (owned by the simulation/analysis engineers).
    type: object
    default: {}

  campaign:
    description: The grid of cases, volume fractions and seeds to simulate (owned by analysis).
    type: object
    default: {}

  figures:
    description: Figure options (owned by the figures engineer).
    type: object
    default: {}

  paper:
    description: Manuscript build options (owned by the figures engineer).
    type: object
    default: {}
