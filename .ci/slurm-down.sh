#!/usr/bin/env bash
# Stop what slurm-up.sh started, by PID file (slurmd, slurmctld, slurmdbd, mariadbd, munged).
SLURM_DIR=${1:-/tmp/slurm-local}
stop() { [ -s "$1" ] || return 0; local p; p=$(cat "$1"); kill "$p" 2>/dev/null || return 0
         for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || return 0; sleep 0.1; done; kill -9 "$p" 2>/dev/null || true; }
stop "$SLURM_DIR/slurmd.pid"; stop "$SLURM_DIR/slurmctld.pid"; stop "$SLURM_DIR/slurmdbd.pid"
stop /run/mysqld/mysqld.pid; stop /run/munge/munged.pid
