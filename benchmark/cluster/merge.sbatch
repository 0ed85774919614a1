#!/usr/bin/env bash
# The merge step of a cluster study (benchmark/cluster/study.py merge): checks every log of the
# plan's rounds against the plan (planners, runs per planner, run ranges, seeds) and refuses a
# partial merge, naming the missing runs and the shards they belong to; then merges them into
# OUT/NAME.log in run order, builds the Planner Arena database OUT/NAME.db (and its PDF plots
# with the plan's --plot) with ompl_benchmark_statistics, and the Markdown tables OUT/NAME.md.
# Queued by submit.sh with --dependency=afterany:<array job>: it runs when every task has
# ended, and fails with that message when one did not finish its runs.
#
#   SRC      the source tree (benchmark/cluster/study.py, benchmark/analysis/*.py)
#   PLAN     the study's plan, OUT/NAME.plan.json
#   PARTIAL  1: merge what is there; the database records partial = 1 and missing_runs
#   PYTHON   default /usr/bin/python3
#
#SBATCH --job-name=mcoa-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%x-%j.out
set -euo pipefail
: "${SRC:?}" "${PLAN:?}"
PYTHON="${PYTHON:-/usr/bin/python3}"
opts=()
[[ "${PARTIAL:-0}" == 1 ]] && opts+=(--partial)
exec "$PYTHON" "$SRC/benchmark/cluster/study.py" merge "$PLAN" "${opts[@]}"
