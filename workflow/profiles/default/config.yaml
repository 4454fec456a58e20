# Local defaults of the polysusp workflow (Snakemake 9 workflow profile).
#
# Snakemake looks for a workflow profile in profiles/default/ next to the Snakefile or in the
# working directory; ours lives in workflow/profiles/ (the standard workflow layout), so name
# it explicitly:   snakemake --workflow-profile workflow/profiles/default --configfile ...
# Anything given on the command line replaces the matching key here.
# The file is called config.yaml (not profile.yaml) because every Snakemake 9 release reads
# config.yaml, while profile.yaml is only read by releases newer than 9.16.

# use every core of this machine when -j/--cores is not given
cores: all
# print the shell command of each job (the polysusp simulate call with all its options)
printshellcmds: true
# a job that failed prints its log file (results/logs/...) to the terminal
show-failed-logs: true
# a run interrupted by a crash or a kill is redone; simulate resumes from its checkpoint
rerun-incomplete: true
# no retries on a workstation: a failure here is a bug or a bad input, not a wall-time limit
retries: 0
# seconds to wait for an output file to appear (local disks: short)
latency-wait: 5
