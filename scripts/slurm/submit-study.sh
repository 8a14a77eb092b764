#!/usr/bin/env bash
# Run a roadgrip study on a Slurm cluster, from a login node.
# Usage: scripts/slurm/submit-study.sh STUDY.ron OUT_DIR [PARTITION] [TIME]
#   e.g. scripts/slurm/submit-study.sh data/studies/thermal-pt-at.ron /scratch/$USER/pt-at compute 00:20:00
# The study directory must be on a file system the compute nodes share (scratch, home).
# `roadgrip sweep --slurm` writes OUT_DIR/plan.ron and OUT_DIR/slurm/array.sbatch, submits one
# job array (one task per pending case), follows it with squeue and collects results.csv,
# regressions.csv, summary.csv, plots and report.md. Rerun the same line to resume: only the
# cases whose record is not `Completed` are submitted again.
set -euo pipefail
cd "$(dirname "$0")/../.."
STUDY="${1:?usage: $0 STUDY.ron OUT_DIR [PARTITION] [TIME]}"
OUT="${2:?usage: $0 STUDY.ron OUT_DIR [PARTITION] [TIME]}"
PARTITION="${3:-}"
TIME="${4:-}"
cargo build --release -q -p roadgrip
BIN="${CARGO_TARGET_DIR:-target}/release/roadgrip"

# First the plan: the cases and the upstream work shared between them.
"$BIN" sweep "$STUDY" --dry-run --out "$OUT"

ARGS=(sweep "$STUDY" --slurm --out "$OUT")
[ -n "$PARTITION" ] && ARGS+=(--partition "$PARTITION")
[ -n "$TIME" ] && ARGS+=(--time "$TIME")
# The follower only polls squeue; on clusters that forbid long processes on login nodes, run
# this line itself in a small job: sbatch --wrap "$BIN ${ARGS[*]} --quiet"
"$BIN" "${ARGS[@]}"
echo "results: $OUT/results.csv, report: $OUT/report.md"
