#!/usr/bin/env bash
# Submits one mcoa_benchmark experiment to Slurm as a job array (one shard of CHUNK runs per
# task) plus a merge job that runs when the array has ended; --resume completes it after faults.
# See docs/benchmark.md.
#
#   benchmark/cluster/submit.sh --bench BUILD/benchmark/mcoa_benchmark --out /shared/results/grid60 \
#       --name grid60-meta --runs 30 --chunk 3 [--plot] [--sbatch "extra sbatch options"] -- \
#       --scenario grid60 --planners MCOA,COA,GWO --time 10 --budget paper --seed 1
#   benchmark/cluster/submit.sh --resume /shared/results/grid60 [--name grid60-meta] [--sbatch "..."]
#
# Everything after "--" is passed to mcoa_benchmark. --sbatch options (--partition, --account,
# --time, --mem, ...) go to both jobs and override the scripts' #SBATCH lines. The study's plan
# is OUT/NAME.plan.json (benchmark/cluster/study.py); the jobs' output lands in OUT/slurm-*.out.
# The merge refuses while runs are missing, naming them. --resume DIR submits only the runs no
# readable log of the study holds (tasks killed, timed out or failed at start), then the merge;
# --name picks the study when DIR holds several. Prints the job ids. --dry-run prints what would
# be submitted, without submitting.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="$(cd "$here/../.." && pwd)"
py="${PYTHON:-/usr/bin/python3}"
bench="" out="" name="" runs=30 chunk=1 plot=0 extra="" dry=0 resume="" given=()
usage() { sed -n '2,17p' "$0" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --bench|--out|--name|--runs|--chunk|--sbatch|--resume)
      [[ $# -ge 2 ]] || { echo "submit.sh: $1 needs a value" >&2; exit 2; } ;;&
    --bench|--out|--runs|--chunk|--plot) given+=("$1") ;;&
    --bench) bench="$2"; shift ;;
    --out) out="$2"; shift ;;
    --name) name="$2"; shift ;;
    --runs) runs="$2"; shift ;;
    --chunk) chunk="$2"; shift ;;
    --plot) plot=1 ;;
    --sbatch) extra="$2"; shift ;;
    --resume) resume="$2"; shift ;;
    --dry-run) dry=1 ;;
    --) shift; break ;;
    *) echo "submit.sh: unknown option '$1'" >&2; usage ;;
  esac
  shift
done
[[ -z "$name" || "$name" =~ ^[A-Za-z0-9._+-]+$ ]] || { echo "submit.sh: --name '$name': use letters, digits and ._+- only" >&2; exit 2; }

if [[ -n "$resume" ]]; then
  [[ ${#given[@]} -eq 0 && $# -eq 0 ]] || { echo "submit.sh: --resume DIR takes only --name, --sbatch and --dry-run (the rest is in the study's plan)" >&2; exit 2; }
  out="$(realpath -m -- "$resume")"
  if [[ -z "$name" ]]; then
    shopt -s nullglob
    plans=("$out"/*.plan.json)
    shopt -u nullglob
    [[ ${#plans[@]} -gt 0 ]] || { echo "submit.sh: --resume $out: no study there (no NAME.plan.json; was it submitted with this submit.sh?)" >&2; exit 2; }
    [[ ${#plans[@]} -eq 1 ]] || { echo "submit.sh: --resume $out holds several studies (${plans[*]##*/}): pick one with --name" >&2; exit 2; }
    name="$(basename "${plans[0]}" .plan.json)"
  fi
  plan="$out/$name.plan.json"
  [[ -f "$plan" ]] || { echo "submit.sh: --resume $out: no study '$name' there ($plan missing)" >&2; exit 2; }
  cmd=("$py" "$here/study.py" resume "$plan")
  [[ -n "$extra" ]] && cmd+=("--sbatch=$extra")
  [[ $dry == 1 ]] && cmd+=(--dry-run)
else
  [[ -n "$bench" && -n "$out" && -n "$name" && $# -gt 0 ]] || usage
  [[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --runs '$runs': expected a whole number >= 1" >&2; exit 2; }
  [[ "$chunk" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --chunk '$chunk': expected a whole number >= 1" >&2; exit 2; }
  # The jobs may start in another directory: absolute paths.
  bench="$(realpath -m -- "$bench")"
  out="$(realpath -m -- "$out")"
  [[ -x "$bench" ]] || { echo "submit.sh: --bench '$bench' is not an executable (build it: cmake --build BUILD --target mcoa_benchmark)" >&2; exit 2; }
  plan="$out/$name.plan.json"
  shopt -s nullglob
  stale=("$out/$name".runs*-*.log)
  shopt -u nullglob
  if [[ ( -e "$plan" || ${#stale[@]} -gt 0 ) && $dry == 0 ]]; then
    echo "submit.sh: $out already holds shard logs of '$name' (${stale[0]:-$plan} ...): the merge would mix them in; complete that study with --resume $out --name $name, or remove them, or choose another --name" >&2
    exit 2
  fi
  cmd=("$py" "$here/study.py" plan --bench "$bench" --out "$out" --name "$name" --runs "$runs" --chunk "$chunk"
       --src "$src" "--sbatch=$extra")
  [[ $plot == 1 ]] && cmd+=(--plot)
  [[ $dry == 1 ]] && cmd+=(--dry-run)
  cmd+=(-- "$@")
fi

# study.py prints what it found for the user, and "submit: tasks FILE COUNT ROUND" and
# "submit: sbatch OPTIONS" for this script.
text="$("${cmd[@]}")"
grep -v '^submit: ' <<< "$text" || true
if [[ $dry == 1 ]]; then
  echo "sbatch --parsable --array=0-<tasks - 1> --export=ALL,BENCH=...,TASKS=<round's task file> --output=$out/slurm-%x-%A_%a.out $extra $here/mcoa_benchmark.sbatch"
  echo "sbatch --parsable --dependency=afterany:<array job id> --export=ALL,SRC=$src,PLAN=$plan --output=$out/slurm-%x-%j.out $extra $here/merge.sbatch"
  echo "(dry run: nothing submitted)"
  exit 0
fi
read -r tasks count round <<< "$(sed -n 's/^submit: tasks //p' <<< "$text")"
extra="$(sed -n 's/^submit: sbatch //p' <<< "$text")"
command -v sbatch > /dev/null || { echo "submit.sh: sbatch not found (is this a Slurm login node?)" >&2; exit 1; }
# shellcheck disable=SC2206
extra_args=($extra)
BENCH="$(sed -n 's/^submit: bench //p' <<< "$text")"
export BENCH TASKS="$tasks" SRC="$src" PLAN="$plan" PYTHON="$py"
dep=() array_id=""
if (( count > 0 )); then
  array_id=$(sbatch --parsable --array="0-$(( count - 1 ))" --export=ALL --output="$out/slurm-%x-%A_%a.out" \
                    "${extra_args[@]}" "$here/mcoa_benchmark.sbatch")
  array_id="${array_id%%;*}"  # --parsable prints "id;cluster" on multi-cluster set-ups
  "$py" "$here/study.py" submitted "$plan" "$round" "$array_id"
  # afterany: the merge runs however the tasks ended, and names what is missing if one failed.
  dep=(--dependency="afterany:$array_id")
fi
merge_id=$(sbatch --parsable "${dep[@]}" --export=ALL --output="$out/slurm-%x-%j.out" "${extra_args[@]}" \
                  "$here/merge.sbatch") || {
  echo "submit.sh: sbatch refused the merge job; merge by hand when the tasks have ended: $py $here/study.py merge $plan" >&2
  exit 1
}
merge_id="${merge_id%%;*}"
"$py" "$here/study.py" submitted "$plan" "$round" "$merge_id"
if (( count > 0 )); then
  echo "array job $array_id ($count tasks), merge job $merge_id"
else
  echo "nothing to run; merge job $merge_id"
fi
