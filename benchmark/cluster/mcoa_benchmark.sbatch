#!/usr/bin/env bash
# One mcoa_benchmark shard per Slurm array task: task i runs runs [i*CHUNK, (i+1)*CHUNK) of the
# experiment, with the same seeds a single process would use (seed + run index), so the merged
# result equals a single-process run. Submit with benchmark/cluster/submit.sh, which also queues
# the merge step (merge.sbatch) to run after every task succeeded.
#
# Variables (exported by submit.sh, or set with sbatch --export=...):
#   BENCH      path of the mcoa_benchmark executable (on a shared file system)
#   OUT        output directory (shared file system); shard logs land in OUT/NAME.runsA-B.*
#   NAME       experiment name (the log and database names)
#   RUNS       total runs per planner
#   CHUNK      runs per task
#   ARGS       the remaining mcoa_benchmark arguments (--scenario, --planners, --time, --budget, --seed ...)
#
#SBATCH --job-name=mcoa-bench
#SBATCH --cpus-per-task=1
#SBATCH --mem=4G
#SBATCH --time=04:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
: "${BENCH:?}" "${OUT:?}" "${NAME:?}" "${RUNS:?}" "${CHUNK:?}" "${ARGS:?}"
i="${SLURM_ARRAY_TASK_ID:?this script is meant to run as a Slurm array task}"
a=$(( i * CHUNK ))
b=$(( a + CHUNK < RUNS ? a + CHUNK : RUNS ))
if (( a >= RUNS )); then
  echo "task $i: nothing to do (runs end at $RUNS)"
  exit 0
fi
mkdir -p "$OUT"
# One planner evaluation thread per task, as the local runs: results do not depend on it, but
# the time limits of the OMPL planners are then comparable with run-all.sh's.
# shellcheck disable=SC2086
exec "$BENCH" $ARGS --runs "$RUNS" --run-range "$a:$b" --name "$NAME" --out "$OUT" -q
