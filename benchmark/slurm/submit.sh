#!/usr/bin/env bash
# Submits one mcoa_benchmark experiment to Slurm as a job array (one shard of CHUNK runs per
# task) plus a merge job that runs after all tasks succeeded. See docs/benchmark.md.
#
#   benchmark/slurm/submit.sh --bench BUILD/benchmark/mcoa_benchmark --out /shared/results/grid60 \
#       --name grid60-meta --runs 30 --chunk 3 [--plot] [--sbatch "extra sbatch options"] -- \
#       --scenario grid60 --planners MCOA,COA,GWO --time 10 --budget paper --seed 1
#
# Everything after "--" is passed to mcoa_benchmark. Prints the two job ids. --dry-run prints the
# sbatch commands instead of running them.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="$(cd "$here/../.." && pwd)"
bench="" out="" name="" runs=30 chunk=1 plot=0 extra="" dry=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --bench) bench="$2"; shift ;;
    --out) out="$2"; shift ;;
    --name) name="$2"; shift ;;
    --runs) runs="$2"; shift ;;
    --chunk) chunk="$2"; shift ;;
    --plot) plot=1 ;;
    --sbatch) extra="$2"; shift ;;
    --dry-run) dry=1 ;;
    --) shift; break ;;
    *) echo "submit.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done
[[ -n "$bench" && -n "$out" && -n "$name" && $# -gt 0 ]] || { sed -n '2,11p' "$0"; exit 2; }
tasks=$(( (runs + chunk - 1) / chunk ))
args="$*"
export BENCH="$bench" OUT="$out" NAME="$name" RUNS="$runs" CHUNK="$chunk" ARGS="$args" SRC="$src" PLOT="$plot"
array_cmd=(sbatch --parsable --array="0-$(( tasks - 1 ))" --export=ALL $extra "$here/mcoa_benchmark.sbatch")
if [[ $dry == 1 ]]; then
  echo "BENCH=$BENCH OUT=$OUT NAME=$NAME RUNS=$RUNS CHUNK=$CHUNK ARGS='$ARGS'"
  echo "${array_cmd[*]}"
  echo "sbatch --parsable --dependency=afterok:<array job id> --export=ALL $extra $here/merge.sbatch"
  exit 0
fi
command -v sbatch > /dev/null || { echo "submit.sh: sbatch not found (is this a Slurm login node?)" >&2; exit 1; }
array_id=$("${array_cmd[@]}")
merge_id=$(sbatch --parsable --dependency="afterok:$array_id" --export=ALL $extra "$here/merge.sbatch")
echo "array job $array_id ($tasks tasks), merge job $merge_id"
