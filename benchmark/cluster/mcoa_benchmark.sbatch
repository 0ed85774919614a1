#!/usr/bin/env bash
# One array task of a cluster study: line TASK_ID+1 of TASKS holds its mcoa_benchmark arguments,
# separated by tabs (benchmark/cluster/study.py writes the file from the study's plan). In the
# first round a task is a shard of CHUNK runs, [i*CHUNK, (i+1)*CHUNK), of every planner, with
# the seeds a single process would use (seed + run index), so the merged result equals a
# single-process run; after submit.sh --resume a task runs what a killed or failed task left.
# Submit with benchmark/cluster/submit.sh, which also queues the merge step (merge.sbatch).
#
# Variables (exported by submit.sh, or set with sbatch --export=...):
#   BENCH      path of the mcoa_benchmark executable (on a shared file system)
#   TASKS      the round's task file, OUT/NAME.round<N>.tasks (shared file system)
#
#SBATCH --job-name=mcoa-bench
#SBATCH --cpus-per-task=1
#SBATCH --mem=4G
#SBATCH --time=04:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
: "${BENCH:?}" "${TASKS:?}"
i="${SLURM_ARRAY_TASK_ID:?this script is meant to run as a Slurm array task}"
line="$(sed -n "$(( i + 1 ))p" "$TASKS")"
[[ -n "$line" ]] || { echo "task $i: $TASKS has no line $(( i + 1 ))" >&2; exit 2; }
IFS=$'\t' read -r -a args <<< "$line"
# exec: scancel's and the time limit's SIGTERM reach mcoa_benchmark itself, which writes the log
# of the runs it finished at once and exits 143 (Slurm sends SIGKILL KillWait seconds later).
# One planner evaluation thread per task, as the local runs: results do not depend on it, but
# the time limits of the OMPL planners are then comparable with run-all.sh's.
exec "$BENCH" "${args[@]}"
