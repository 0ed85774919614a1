#!/usr/bin/env bash
# Submits one mcoa_benchmark experiment to Slurm as a job array (one shard of CHUNK runs per
# task) plus a merge job that runs after all tasks succeeded. See docs/benchmark.md.
#
#   benchmark/cluster/submit.sh --bench BUILD/benchmark/mcoa_benchmark --out /shared/results/grid60 \
#       --name grid60-meta --runs 30 --chunk 3 [--plot] [--sbatch "extra sbatch options"] -- \
#       --scenario grid60 --planners MCOA,COA,GWO --time 10 --budget paper --seed 1
#
# Everything after "--" is passed to mcoa_benchmark. --sbatch options (--partition, --account,
# --time, --mem, ...) go to both jobs and override the scripts' #SBATCH lines. The jobs' own
# output lands in OUT/slurm-*.out. Prints the two job ids. --dry-run prints the sbatch commands.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="$(cd "$here/../.." && pwd)"
bench="" out="" name="" runs=30 chunk=1 plot=0 extra="" dry=0
usage() { sed -n '2,11p' "$0" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --bench|--out|--name|--runs|--chunk|--sbatch)
      [[ $# -ge 2 ]] || { echo "submit.sh: $1 needs a value" >&2; exit 2; } ;;&
    --bench) bench="$2"; shift ;;
    --out) out="$2"; shift ;;
    --name) name="$2"; shift ;;
    --runs) runs="$2"; shift ;;
    --chunk) chunk="$2"; shift ;;
    --plot) plot=1 ;;
    --sbatch) extra="$2"; shift ;;
    --dry-run) dry=1 ;;
    --) shift; break ;;
    *) echo "submit.sh: unknown option '$1'" >&2; usage ;;
  esac
  shift
done
[[ -n "$bench" && -n "$out" && -n "$name" && $# -gt 0 ]] || usage
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --runs '$runs': expected a whole number >= 1" >&2; exit 2; }
[[ "$chunk" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --chunk '$chunk': expected a whole number >= 1" >&2; exit 2; }
[[ "$name" =~ ^[A-Za-z0-9._+-]+$ ]] || { echo "submit.sh: --name '$name': use letters, digits and ._+- only" >&2; exit 2; }
# The jobs may start in another directory: absolute paths.
bench="$(realpath -m -- "$bench")"
out="$(realpath -m -- "$out")"
[[ -x "$bench" ]] || { echo "submit.sh: --bench '$bench' is not an executable (build it: cmake --build BUILD --target mcoa_benchmark)" >&2; exit 2; }
shopt -s nullglob
stale=("$out/$name".runs*-*.log)
shopt -u nullglob
if [[ ${#stale[@]} -gt 0 && $dry == 0 ]]; then
  echo "submit.sh: $out already holds shard logs of '$name' (${stale[0]} ...): the merge would mix them in; remove them or choose another --name" >&2
  exit 2
fi
tasks=$(( (runs + chunk - 1) / chunk ))
args="$*"
export BENCH="$bench" OUT="$out" NAME="$name" RUNS="$runs" CHUNK="$chunk" ARGS="$args" SRC="$src" PLOT="$plot"
# shellcheck disable=SC2206
extra_args=($extra)
array_cmd=(sbatch --parsable --array="0-$(( tasks - 1 ))" --export=ALL --output="$out/slurm-%x-%A_%a.out"
           "${extra_args[@]}" "$here/mcoa_benchmark.sbatch")
# --kill-on-invalid-dep: when a task fails, Slurm cancels the merge job instead of keeping it
# pending for ever (whatever the cluster's DependencyParameters say).
merge_cmd=(sbatch --parsable --kill-on-invalid-dep=yes --export=ALL --output="$out/slurm-%x-%j.out"
           "${extra_args[@]}")
if [[ $dry == 1 ]]; then
  echo "BENCH=$BENCH OUT=$OUT NAME=$NAME RUNS=$RUNS CHUNK=$CHUNK ARGS='$ARGS'"
  echo "${array_cmd[*]}"
  echo "${merge_cmd[*]} --dependency=afterok:<array job id> $here/merge.sbatch"
  exit 0
fi
command -v sbatch > /dev/null || { echo "submit.sh: sbatch not found (is this a Slurm login node?)" >&2; exit 1; }
mkdir -p "$out"
array_id=$("${array_cmd[@]}")
array_id="${array_id%%;*}"  # --parsable prints "id;cluster" on multi-cluster set-ups
merge_id=$("${merge_cmd[@]}" --dependency="afterok:$array_id" "$here/merge.sbatch") || {
  echo "submit.sh: sbatch refused the merge job; array job $array_id runs without it: merge by hand with SRC=$src OUT=$out NAME=$name $here/merge.sbatch" >&2
  exit 1
}
merge_id="${merge_id%%;*}"
echo "array job $array_id ($tasks tasks), merge job $merge_id"
