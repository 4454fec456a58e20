#!/usr/bin/env bash
# Same comparison as run.sh, with the real workflow: 6 smoke-tier runs (N = 40, strain 0.5)
# through the repository's slurm profile, as individual jobs, as one SLURM array, and as
# Snakemake groups of 3 (one CPU each). Needs a cluster (bash .ci/slurm-up.sh).
# Usage: bash benchmarks/slurm_grouping/run_smoke.sh     (prints one line per mode)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/../.." && pwd)
PART=$(sinfo -h -o %P | tr -d '*' | head -1)
TARGETS=()
for c in mono bi_d2_z0.35 bi_d2_z0.65; do for p in 0.55 0.60; do
  TARGETS+=("results/runs/case~$c/phi~$p/seed~1.nc"); done; done
run() {
  local name=$1; shift
  local d; d=$(mktemp -d)
  cat > "$d/bench.yaml" <<YAML
campaign:
  groups:
    - {name: bench, mono: true, bidisperse: {delta: [2], zeta: [0.35, 0.65]}, phi: [0.55, 0.60]}
    - {name: poly, normal: {alpha: [0.20]}, phi: [0.60]}
YAML
  local before; before=$(squeue --states=all -h -o %i | wc -l)
  local t0; t0=$(date +%s.%N)
  timeout -s INT -k 20 900 python -m snakemake --snakefile "$REPO/Snakefile" --directory "$d" \
    --workflow-profile "$REPO/workflow/profiles/slurm" -j 8 --retries 0 --latency-wait 5 \
    --default-resources slurm_partition="$PART" --slurm-status-command squeue \
    --slurm-init-seconds-before-status-checks 2 -q all --nocolor "$@" "${TARGETS[@]}" \
    --configfile "$REPO/config/smoke.yaml" "$d/bench.yaml" > "$d/log.txt" 2>&1 \
    || { echo "$name FAILED ($d/log.txt)"; tail -5 "$d/log.txt"; return; }
  local t1; t1=$(date +%s.%N)
  local after; after=$(squeue --states=all -h -o %i | wc -l)
  local cpu; cpu=$(cat "$d"/results/benchmarks/simulate/*/*/*.tsv | awk '$1 != "s" {s += $1} END {printf "%.0f", s}')
  printf '%-30s wall %6.1f s  sbatch records %2d  sum of job wall times %s s  load %s\n' \
    "$name" "$(echo "$t1 - $t0" | bc)" $((after - before)) "$cpu" "$(cut -d' ' -f1 /proc/loadavg)"
  rm -rf "$d"
}
[ -n "${SKIP_INDIVIDUAL:-}" ] || run "individual jobs"
[ -n "${ONLY_INDIVIDUAL:-}" ] || run "array (--slurm-array-jobs)" --slurm-array-jobs simulate
[ -n "${ONLY_INDIVIDUAL:-}" ] || run "groups of 3 (--cores 1)" --groups simulate=sims --group-components sims=3 --cores 1
