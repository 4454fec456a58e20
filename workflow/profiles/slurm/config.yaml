# SLURM execution of the polysusp workflow (Snakemake 9 workflow profile for
# snakemake-executor-plugin-slurm; install it with  pip install 'polysusp[slurm]').
#
#   snakemake --workflow-profile workflow/profiles/slurm --configfile config/paper.yaml \
#             --default-resources slurm_partition=<partition> slurm_account=<account>
#
# Partition and account are user settings: give them on the command line as above, or in a
# user profile (~/.config/snakemake/<name>/config.yaml, used with --profile <name>).
# This profile deliberately sets no `default-resources`: a workflow profile replaces the
# whole `default-resources` key of every --profile, so any entry here would silently drop
# the partition and account of a user profile. Every rule declares its own runtime and
# mem_mb; simulate scales them with N, strain and the retry attempt
# (polysusp.analysis.campaign.estimate_resources, simulation.cost in the config).
# The file is named config.yaml (read by every Snakemake 9 release; profile.yaml only by
# releases newer than 9.16). Command-line options replace the matching keys here.
# Choice of one job per run (no grouping, no arrays): README "Running on a SLURM cluster".

# submit jobs through sbatch and poll their state
executor: slurm
# jobs queued or running at the same time (one job = one run, or one aggregation)
jobs: 200
# a failed job (wall time or memory exceeded, node failure) is resubmitted twice; simulate
# asks for `attempt` times its first runtime and mem_mb, and resumes from its checkpoint
retries: 2
# a job interrupted by a crash of the submitting Snakemake is redone (resuming likewise)
rerun-incomplete: true
# keep running the other independent runs of a campaign when one fails
keep-going: true
# shared cluster filesystems can take a while to show a file written on a compute node
latency-wait: 60
# a failed job prints its log file (results/logs/...) to the terminal
show-failed-logs: true
# print each job's command (the polysusp simulate call with all its options)
printshellcmds: true
# SIGTERM to each simulate job 5 min (SLURM's timer: up to 6 min) before its time limit:
# polysusp simulate writes its checkpoint and exits, and the retry (asking for twice the
# runtime) resumes from it. A run that ends in the seconds between the limit and SLURM's kill
# is reported TIMEOUT and its finished run file deleted; the retry rewrites it from the final
# checkpoint that --keep-checkpoint leaves (README). Jobs asking for less than ~6 min (the
# smoke tier) must drop the signal:
#   --set-resources "simulate:slurm_extra=''"
# A --set-resources on the command line replaces this whole key: repeat the entry there.
set-resources:
  simulate:
    slurm_extra: "'--signal=TERM@300'"
# be kind to the scheduler: at most 5 sbatch calls per second (status queries are already
# spaced by the plugin: 40 s after submission, then 10 s longer each time nothing finished)
max-jobs-per-second: 5
