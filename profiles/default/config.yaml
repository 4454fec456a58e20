# Local defaults of the polysusp workflow (Snakemake 9 workflow profile).
#
# Snakemake reads profiles/default/ next to the Snakefile by itself, so plain
# `snakemake -j2` uses these (the SLURM profile, workflow/profiles/slurm, is named
# explicitly and replaces this one). Anything given on the command line replaces the
# matching key here; `--workflow-profile none` ignores the file. It is applied after a
# user profile (--profile), so it sets only what a workstation needs beyond Snakemake's
# defaults (which include no retries and a 5-s latency wait; -j/--cores stays yours to give).
# The file is called config.yaml (not profile.yaml) because every Snakemake 9 release reads
# config.yaml, while profile.yaml is only read by releases newer than 9.16.

# print the shell command of each job (the polysusp simulate call with all its options)
printshellcmds: true
# a job that failed prints its log file (results/logs/...) to the terminal
show-failed-logs: true
# a run interrupted by a crash or a kill is redone; simulate resumes from its checkpoint
rerun-incomplete: true
# the job rate limiter: Snakemake re-runs its scheduling pass one span after every pass,
# and every finished job starts one more such chain (snakemake/snakemake pull request 3744),
# so with the default 100/1s a tier's Snakemake process spends 10 % of a core on passes
# that start nothing; a 10-s span does a tenth of them (docs/measurements.md). The
# workflow's onsuccess/onerror hooks stop the pending timers, so Snakemake still exits at once.
max-jobs-per-timespan: 1000/10s
