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
    enum: [smoke, default, decide, paper]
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
    description: >-
      Settings shared by every run of the campaign (polysusp simulate options) and the cost
      model for scheduler requests (polysusp.analysis.campaign). A campaign group may override
      n_particles, strain, transient, seeds, target_error and max_strain.
    type: object
    default: {}
    additionalProperties: false
    properties:
      n_particles:
        description: Particles per run; cases run with another N get an _N<n> suffix (paper 1000).
        type: integer
        minimum: 2
        default: 1000
      strain:
        description: Run length in strain units (paper 30).
        type: number
        exclusiveMinimum: 0
        default: 30.0
      transient:
        description: Strain discarded at the start of every run before averaging (paper 2).
        type: number
        minimum: 0
        default: 2.0
      sample_interval:
        description: Strain between stress samples; strain must be a multiple of it.
        type: number
        exclusiveMinimum: 0
        default: 0.01
      seeds:
        description: Seeds of the random initial configurations; one run per seed (>= 2 for error bars).
        type: array
        items: {type: integer, minimum: 0}
        minItems: 1
        uniqueItems: true
        default: [1, 2]
      snapshots:
        description: Configurations stored per run file (evenly spaced, last at the end).
        type: integer
        minimum: 0
        default: 2
      threads:
        description: Threads per simulation job (numba); 1 lets -j run that many jobs at once.
        type: integer
        minimum: 1
        default: 1
      checkpoint_every:
        description: Wall-clock seconds between checkpoints of a running simulation.
        type: number
        exclusiveMinimum: 0
        default: 300.0
      target_error:
        description: >-
          Precision-targeted runs (polysusp simulate --target-error): stop a run once the
          relative standard error of its mean eta_r (polysusp.stats.time_average) is at most
          this with a decidable error, checked every half strain after strain, which becomes
          the least run length; null runs every job for exactly strain.
        type: [number, "null"]
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: null
      max_strain:
        description: Longest a precision-targeted run may go [strain]; required with target_error.
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
      model:
        description: >-
          Contact and integration parameters passed to polysusp simulate (docs/model.md).
          Defaults are those of polysusp.sim.params.ModelParams (a test keeps them equal).
        type: object
        default: {}
        additionalProperties: false
        properties:
          mu:
            description: Interparticle friction coefficient (paper 0.2).
            type: number
            minimum: 0
            default: 0.2
          kn:
            description: >-
              Normal spring constant [6 pi eta0 a gammadot]. No default on purpose: when
              absent, polysusp simulate applies its phi-dependent rule
              (polysusp.sim.stiffness.initial_stiffness) and tunes kn during the transient.
            type: number
            exclusiveMinimum: 0
          tc:
            description: Normal contact relaxation time [strain].
            type: number
            default: 0.001
          disp_max:
            description: Largest non-affine displacement per step [mean radius].
            type: number
            exclusiveMinimum: 0
            default: 0.002
          step_kn:
            description: >-
              Stiffness above which the step's displacement shrinks as step_kn / kn, so that
              the stiff tangential springs stay resolved when the tuner raises kn
              (docs/simulator.md); .inf for LF_DEM's fixed bound.
            type: number
            exclusiveMinimum: 0
            default: 50000.0
          springs:
            description: >-
              Tangential springs of sticking contacts: linearly implicit over the step bound
              (default), explicit in the predictor-corrector as in LF_DEM (use with disp_max
              0.001 and solver_tol 1e-6), or implicit over half the step bound
              (docs/simulator.md).
            type: string
            enum: [explicit, implicit, midpoint]
            default: implicit
          solver:
            description: Linear solver of the resistance problem.
            type: string
            enum: [pcg, dilu, direct]
            default: pcg
          solver_tol:
            description: Relative residual of the CG solves in the time steps (LF_DEM's direct solver is exact; 1e-6 up to 8325d2a).
            type: number
            exclusiveMinimum: 0
            default: 0.001
      cost:
        description: >-
          Cost model of one run, for scheduler requests: runtime = safety * (overhead_s +
          N * strain * steps_per_strain * seconds_per_particle_step); mem = mem_base_mb +
          mem_per_particle_mb * N. Defaults measured with polysusp simulate on this machine.
        type: object
        default: {}
        additionalProperties: false
        properties:
          overhead_s:
            description: Start-up time of a run (imports, initial packing) [s].
            type: number
            minimum: 0
            default: 10.0
          seconds_per_particle_step:
            description: CPU time per particle per time step on one core [s] (median 1.9e-5 over 34 default-tier runs, benchmarks/fit_cost_model.py).
            type: number
            exclusiveMinimum: 0
            default: 1.9e-5
          steps_per_strain:
            description: Adaptive time steps per strain unit in dense suspensions (the largest of those runs, 6300).
            type: number
            exclusiveMinimum: 0
            default: 6300.0
          safety:
            description: Factor on the estimated runtime for the scheduler request.
            type: number
            minimum: 1
            default: 2.0
          mem_base_mb:
            description: Memory of a run independent of N [MB].
            type: number
            minimum: 0
            default: 600.0
          mem_per_particle_mb:
            description: Memory per particle [MB].
            type: number
            minimum: 0
            default: 0.3

  campaign:
    description: >-
      The grid of runs: named groups (one per figure need), each naming cases and the volume
      fractions at which to run them; the union, deduplicated, is the job list
      (polysusp.analysis.campaign.expand_campaign).
    type: object
    default: {}
    additionalProperties: false
    properties:
      groups:
        description: >-
          Groups of cases x phi, one per figure need (a list, so that a tier file replaces it
          whole); zeta 0 and 1 of a bidisperse scan are the monodisperse runs.
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [name, phi]
          properties:
            name:
              description: Name of the group (what it is for), used in error messages.
              type: string
            mono:
              description: Include the monodisperse case.
              type: boolean
              default: false
            bidisperse:
              description: Bidisperse cases, every delta with every zeta.
              type: object
              additionalProperties: false
              required: [delta, zeta]
              properties:
                delta:
                  description: Size ratios a_l/a_s.
                  type: array
                  items: {type: number, minimum: 1}
                zeta:
                  description: Large-particle volume fractions phi_l/phi (two decimals).
                  type: array
                  items: {type: number, minimum: 0, maximum: 1}
            normal:
              description: Truncated normal radius distributions.
              type: object
              additionalProperties: false
              required: [alpha]
              properties:
                alpha:
                  description: Polydispersities std(a)/<a> (two decimals).
                  type: array
                  items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
            lognormal:
              description: Log-normal radius distributions.
              type: object
              additionalProperties: false
              required: [alpha]
              properties:
                alpha:
                  description: Polydispersities std(a)/<a> (two decimals).
                  type: array
                  items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
            poly:
              description: Run the polydisperse cases themselves (false - only their equivalents).
              type: boolean
              default: true
            equivalent:
              description: Also run the statistically equivalent bidisperse system of each polydisperse case.
              type: boolean
              default: false
            phi:
              description: Volume fractions (two decimals).
              type: array
              items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.74}
              minItems: 1
            n_particles:
              description: Particle number of this group (cases get an _N<n> suffix if it differs from simulation.n_particles).
              type: integer
              minimum: 2
            strain:
              description: Run length of this group [strain] (default simulation.strain).
              type: number
              exclusiveMinimum: 0
            transient:
              description: Transient of this group [strain] (default simulation.transient).
              type: number
              minimum: 0
            seeds:
              description: Seeds of this group (default simulation.seeds).
              type: array
              items: {type: integer, minimum: 0}
              minItems: 1
            claims:
              description: >-
                Keys of the claims (column key of claims.csv) this group's runs decide: the
                target claim_<key> runs the runs of every group naming it and writes
                results/claims/<key>.csv.
              type: array
              items: {type: string, pattern: "^[A-Za-z0-9_.]+$"}
            target_error:
              description: Precision target of this group (default simulation.target_error).
              type: [number, "null"]
              exclusiveMinimum: 0
              exclusiveMaximum: 1
            max_strain:
              description: Strain cap of this group's targeted runs (default simulation.max_strain).
              type: [number, "null"]
              exclusiveMinimum: 0
      particle_stress:
        description: Runs feeding particle_stress.nc (polydisperse cases and their equivalents).
        type: object
        default: {}
        additionalProperties: false
        properties:
          phi:
            description: Volume fraction of the per-particle stress figure (paper 0.6).
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 0.74
            default: 0.6
      pair_distribution:
        description: Runs feeding pair_distribution.nc (bidisperse cases of one delta at one phi).
        type: object
        default: {}
        additionalProperties: false
        properties:
          delta:
            description: Size ratio of the pair-distribution figure (paper 2).
            type: number
            default: 2
          phi:
            description: Volume fraction of the pair-distribution figure (paper 0.6).
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 0.74
            default: 0.6
      fit_min_points:
        description: Fewest volume fractions for a Maron-Pierce fit of a case.
        type: integer
        minimum: 2
        default: 3
      claims:
        description: Settings of the paper-statement checks (results/tables/claims.csv).
        type: object
        default: {}
        additionalProperties: false
        properties:
          phi:
            description: Volume fraction of the reductions and the zeta minimum (paper 0.6).
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 0.74
            default: 0.6
          deltas:
            description: Size ratios of the zeta-minimum claims (paper 2, 3, 4).
            type: array
            items: {type: number, minimum: 1}
            default: [2, 3, 4]
          collapse_tolerance:
            description: Largest RMS of ln eta_r about Maron-Pierce(phi/phi_m) that counts as a collapse.
            type: number
            exclusiveMinimum: 0
            default: 0.15

  figures:
    description: Options of the paper figures (polysusp.figures; rules in workflow/rules/figures.smk).
    type: object
    default: {}
    additionalProperties: false
    properties:
      illustration:
        description: >-
          Figure 1: which run files are sliced. The polysusp case <family>_a<alpha> and its
          equivalent bidisperse case at phi (nearest available pair if the tier lacks it).
        type: object
        default: {}
        additionalProperties: false
        properties:
          family:
            description: Size distribution family of the left panel.
            type: string
            enum: [normal, lognormal]
            default: normal
          alpha:
            description: Polydispersity of the left panel.
            type: number
            exclusiveMinimum: 0
            default: 0.2
          phi:
            description: Volume fraction of the two runs.
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 0.74
            default: 0.6
          seed:
            description: Seed of the two runs (null = the smallest seed that both have).
            type: [integer, "null"]
            default: null
          snapshot:
            description: Snapshot index of the run file to slice (-1 = the last one).
            type: integer
            default: -1
      eta_zeta:
        description: Figure 2, eta_r against zeta.
        type: object
        default: {}
        additionalProperties: false
        properties:
          deltas:
            description: Size ratios delta drawn, one curve each.
            type: array
            items: {type: number, minimum: 1}
            default: [2, 3, 4]
          phi:
            description: Volume fraction (the largest simulated one is used if the tier lacks it).
            type: number
            default: 0.6
      bidisperse_rheology:
        description: Figure 3, eta_r, N1, N2, Pi against zeta at several phi.
        type: object
        default: {}
        additionalProperties: false
        properties:
          delta:
            description: Size ratio delta of the figure.
            type: number
            minimum: 1
            default: 3
          phis:
            description: Volume fractions drawn (null = every simulated phi >= phi_min).
            type: [array, "null"]
            items: {type: number}
            default: null
          phi_min:
            description: Smallest phi drawn when phis is null.
            type: number
            default: 0.5
          min_zetas:
            description: A phi is drawn only if at least this many values of zeta were simulated.
            type: integer
            minimum: 1
            default: 2
      pair_distribution:
        description: Figure 4, pair distribution functions.
        type: object
        default: {}
        additionalProperties: false
        properties:
          delta:
            description: Size ratio delta of the bidisperse suspensions shown.
            type: number
            minimum: 1
            default: 2
          zetas:
            description: Columns of the grid, values of zeta.
            type: array
            items: {type: number, minimum: 0, maximum: 1}
            default: [0.15, 0.35, 0.5, 0.65, 0.85]
          vmax:
            description: Top of the shared colour scale of g (null = largest 99.5th percentile).
            type: [number, "null"]
            default: null
      collapse:
        description: Figure 5, eta_r against phi and phi/phi_m for bidisperse suspensions.
        type: object
        default: {}
        additionalProperties: false
        properties:
          deltas:
            description: Size ratios delta drawn.
            type: array
            items: {type: number, minimum: 1}
            default: [2, 3, 4]
          zeta:
            description: Large-particle volume fraction zeta of the cases drawn.
            type: number
            default: 0.65
          with_mono:
            description: Draw the monodisperse suspension too.
            type: boolean
            default: true
      collapse_poly:
        description: Figure 7, the collapse with the polydisperse suspensions added.
        type: object
        default: {}
        additionalProperties: false
        properties:
          deltas:
            description: Size ratios delta of the bidisperse cases (as figure 5).
            type: array
            items: {type: number, minimum: 1}
            default: [2, 3, 4]
          zeta:
            description: zeta of the bidisperse cases (as figure 5).
            type: number
            default: 0.65
          families:
            description: Polydisperse families added.
            type: array
            items: {type: string, enum: [normal, lognormal]}
            default: [normal, lognormal]
      poly_rheology:
        description: Figure 9, rheology against alpha with the equivalent bidisperse systems.
        type: object
        default: {}
        additionalProperties: false
        properties:
          phis:
            description: Volume fractions drawn (null = every simulated phi >= phi_min).
            type: [array, "null"]
            items: {type: number}
            default: null
          phi_min:
            description: Smallest phi drawn when phis is null.
            type: number
            default: 0.5
          with_mono:
            description: Draw the monodisperse suspension at alpha = 0.
            type: boolean
            default: true
      particle_stress:
        description: Figure 10, per-particle stress against radius.
        type: object
        default: {}
        additionalProperties: false
        properties:
          quantity:
            description: >-
              Per-particle variable drawn: stress_hyd_xy (6 pi S^H_xy, eta0 gammadot <a>^3) or
              eta_hyd (contribution to eta_r).
            type: string
            enum: [stress_hyd_xy, eta_hyd]
            default: stress_hyd_xy
          bin_width:
            description: Width of the radius bins of the means with error bars [<a>].
            type: number
            exclusiveMinimum: 0
            default: 0.05

  paper:
    description: Manuscript build (workflow/rules/paper.smk; manuscript source in paper/).
    type: object
    default: {}
    additionalProperties: false
    properties:
      source:
        description: >-
          Main Typst file of the manuscript (relative to the repository, or absolute); compiled
          by the typst package from PyPI.
        type: string
        default: paper/paper.typ
      check_captions:
        description: After the build, check (pypdf) that the PDF's text has every caption.
        type: boolean
        default: true
