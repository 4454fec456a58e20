#!/usr/bin/env bash
# Compare how the slurm executor handles many short jobs: one sbatch per job, SLURM array jobs
# (--slurm-array-jobs) and Snakemake job groups (--groups/--group-components).
# Needs a cluster (bash .ci/slurm-up.sh) and snakemake-executor-plugin-slurm.
# Usage: bash benchmarks/slurm_grouping/run.sh [N_JOBS] [WORK_S]   (prints one line per mode)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
N=${1:-8}; W=${2:-2}
COMMON=(--executor slurm -j 8 --snakefile "$HERE/Snakefile" --config n_jobs="$N" work_s="$W"
        --default-resources slurm_partition=debug runtime=5 mem_mb=300
        --slurm-status-command squeue --slurm-init-seconds-before-status-checks 2 -q all)
run() {
  local name=$1; shift
  local d; d=$(mktemp -d); cd "$d"
  local before; before=$(squeue --states=all -h -o %i | wc -l)
  local t0; t0=$(date +%s.%N)
  timeout -s INT -k 10 600 snakemake "${COMMON[@]}" "$@" >log.txt 2>&1 || { echo "$name FAILED"; tail log.txt; }
  local t1; t1=$(date +%s.%N)
  local after; after=$(squeue --states=all -h -o %i | wc -l)
  printf '%-28s wall %6.1f s  slurm records %3d\n' "$name" "$(echo "$t1 - $t0" | bc)" $((after - before))
  cd - >/dev/null; rm -rf "$d"
}
[ -n "${ONLY_GROUPS:-}" ] || run "individual"
[ -n "${ONLY_GROUPS:-}" ] || run "array (sim)" --slurm-array-jobs sim
run "group (2 x N/2, --cores 1)" --groups sim=sims --group-components sims=$((N / 2)) --cores 1
run "group (1 x N, --cores 2)" --groups sim=sims --group-components sims="$N" --cores 2
