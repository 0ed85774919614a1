#!/usr/bin/env bash
# The path-objective study of issue 25: objectives OMPL's optimal planners cannot express
# (turning angle, curvature, angle over length: whole-path terms, docs/objectives.md) and a
# clearance band, soft and hard, on seeded random maps, two game-map crops and the UAV world with
# a fixed-wing's limits; the MCOA planner against the optimisers of the core in the same pipeline
# (CMA-ES, xNES, SaDE, STOMP, COA, GWO, PSO, the null optimizer; each seeded from the planner's
# first path and cold) and OMPL's Informed RRT*, BIT* and AIT* on the additive part (scored on the
# true objective, raw or after OMPL's PathSimplifier), RRT* in OMPL's Dubins space for the
# curvature objectives and, with OMPL >= 1.6, RRT* and BIT* in OwenStateSpace in the UAV world.
# Every run goes through mcoa_benchmark (ompl::tools::Benchmark logs); objective_study.py reads
# them and writes the tables, the Wilcoxon tests with Holm's correction and the anytime plots.
#
#   benchmark/experiments/objective-study.sh [--quick] [--build DIR] [--out DIR] [--jobs N]
#       [--seeds N] [--uav-seeds N] [--uav-worlds N] [--maps N] [--limits "0.1 1 5"] [--evals N] [--objectives LIST]
#       [--planners LIST] [--cold LIST] [--long-seeds N] [--long-optimisers LIST] [--parts time,evals]
#       [--also LIST] [--results FILE] [--estimate]
#
#   --quick       a small version (one small random map, the hard UAV world, 2 objectives, 3
#                 planners, 0.1 s, 2 seeds, 2000 evaluations): seconds; ctest runs it
#   --seeds N     runs (seeds 1..N) per planner, scenario, objective and limit (default 20)
#   --uav-seeds N   the same in the UAV world (default: --seeds; one scenario needs more seeds for
#                 a paired test to reach p < 0.01 after Holm's correction)
#   --uav-worlds N  also N seeded random UAV worlds (uav_worlds.py, world seed $OBJ_MAP_SEED) under
#                 the hard limits and, for the objective uav-limits, the soft terms of
#                 uav-limits.yaml: a class of their own (fresh-uav), with --seeds each (default 0)
#   --maps N      random block maps (default 20; mcoa_route_maps, map seed $OBJ_MAP_SEED, default 4201)
#   --limits L    time limits, seconds (default "0.1 1 5")
#   --evals N     the equal-evaluation budget of the optimisers (default 20000; part "evals")
#   --objectives  a comma-separated subset of the objectives below (default: all)
#   --planners    a comma-separated subset of the planner groups: seeded, cold, ompl, curved
#                 (default all four)
#   --cold LIST   the optimisers also run cold (warm_start=off), space-separated (default: all)
#   --long-seeds N, --long-optimisers LIST   at limits of 3 s and more: the seeds (grids; default
#                 --seeds) and the optimisers (default all; given, the cold runs are left out there)
#   --parts P     time (every planner at each limit), evals (the optimisers at --evals), or both
#   --also LIST   more planner specs, comma-separated, in every time experiment (an ablation:
#                 e.g. MCOA/fillet=0); they appear as planners of their own in the tables
#   --results F   also replace the objective-study block of F (e.g. benchmark/RESULTS.md) and copy
#                 the anytime plots to docs/images/ (F = benchmark/RESULTS.md) or beside F
#   --estimate    print the job list's cost and stop
# Environment: PYTHON (default /usr/bin/python3), OBJ_MAP_SEED.
#
# Objectives, fixed before any result (docs/objectives.md gives the reasons): on the grids, path
# length plus one term, its weight the share 0.3 of the exact shortest path's length (the rule
# "a soft term between a tenth and a half of the best path's cost"); on the UAV world the
# fixed-wing limits of data/worlds/uav-limits.yaml (soft) and uav-limits-hard.yaml (hard).
set -euo pipefail

invocation="benchmark/experiments/objective-study.sh $*"
[[ -n "${OBJ_MAP_SEED:-}" ]] && invocation="OBJ_MAP_SEED=$OBJ_MAP_SEED $invocation"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
PYTHON="${PYTHON:-/usr/bin/python3}"
quick=0; build="$root/build"; out=""; jobs="$(nproc 2>/dev/null || echo 2)"
seeds=20; uav_seeds=""; uav_worlds=0; nmaps=20; cold=""; long_seeds=""; long_optimisers=""; limits="0.1 1 5"; evals=20000; objectives=""; groups="seeded,cold,ompl,curved"
parts="time,evals"; results=""; estimate=0; also=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) quick=1 ;;
    --build) build="$2"; shift ;;
    --out) out="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    --seeds) seeds="$2"; shift ;;
    --uav-seeds) uav_seeds="$2"; shift ;;
    --uav-worlds) uav_worlds="$2"; shift ;;
    --cold) cold="$2"; shift ;;
    --long-seeds) long_seeds="$2"; shift ;;
    --long-optimisers) long_optimisers="$2"; shift ;;
    --maps) nmaps="$2"; shift ;;
    --limits) limits="$2"; shift ;;
    --evals) evals="$2"; shift ;;
    --objectives) objectives="$2"; shift ;;
    --planners) groups="$2"; shift ;;
    --parts) parts="$2"; shift ;;
    --results) results="$2"; shift ;;
    --also) also="$2"; shift ;;
    --estimate) estimate=1 ;;
    -h|--help) sed -n '2,45p' "$0"; exit 0 ;;
    *) echo "objective-study.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
uav_seeds="${uav_seeds:-$seeds}"; long_seeds="${long_seeds:-$seeds}"
study_prog=objective-study.sh
source "$here/study-args.sh"
check_counts "$seeds" "$uav_seeds" "$long_seeds" "$nmaps" "$jobs" "$evals"
[[ "$uav_worlds" =~ ^[0-9]+$ ]] && (( uav_worlds <= 1000 )) ||
  { echo "objective-study.sh: --uav-worlds '$uav_worlds' is not an integer in 0..1000" >&2; exit 2; }
build="$(cd "$build" && pwd)"
bench="$build/benchmark/mcoa_benchmark"
mapgen="$build/benchmark/mcoa_route_maps"
for exe in "$bench" "$mapgen"; do
  [[ -x "$exe" ]] || { echo "objective-study.sh: $exe is missing: cmake --build $build --target mcoa_benchmark mcoa_route_maps" >&2; exit 1; }
done

# name|class|objective spec (grids) or world file (uav)
OBJECTIVES=(
  "turn|grid|turn/limit=45/leg=1/share=0.3"
  "aol|grid|aol/share=0.3"
  "curvature|grid|curvature/radius=1/share=0.3"
  "clearance|grid|clearance/band=1/share=0.3"
  "turn-hard|grid|turn/limit=45/leg=1/hard"
  "curvature-hard|grid|curvature/radius=1/hard"
  "uav-limits|uav|$root/data/worlds/uav-limits.yaml"
  "uav-limits-hard|uav|$root/data/worlds/uav-limits-hard.yaml"
)
OPTIMISERS="MCOA CMAES xNES SaDE STOMP COA GWO PSO Random"
check_one_of --parts "$parts" time evals
check_one_of --planners "$groups" seeded cold ompl curved
[[ -z $objectives ]] || check_one_of --objectives "$objectives" $(for e in "${OBJECTIVES[@]}"; do echo "${e%%|*}"; done)
check_limits "$limits"
owen="" dubins=""
"$bench" --list | grep -q '^OwenRRTstar' && owen="OwenRRTstar,OwenBITstar"
"$bench" --list | grep -q '^DubinsRRTstar' && dubins=1  # OMPL >= 1.7 (OmplCompat.h)
if [[ $quick == 1 ]]; then
  out="${out:-$root/results/objective-quick}"
  seeds=2; uav_seeds=2; nmaps=1; limits="0.1"; evals=2000
  objectives="${objectives:-curvature-hard,uav-limits-hard}"
  map_args=(--min-size 32 --max-size 36)
  game_maps=""
  OPTIMISERS="MCOA STOMP"
else
  out="${out:-$root/results/objective-study}"
  map_args=()
  game_maps="$(ls "$root"/data/maps/hog2-*.map)"
fi
mkdir -p "$out"
out="$(cd "$out" && pwd)"
"$mapgen" --count "$nmaps" --seed "${OBJ_MAP_SEED:-4201}" "${map_args[@]}" --out "$out/maps" > /dev/null
random_maps="$(ls "$out"/maps/random-*.map)"
fresh_uav=""
if (( uav_worlds > 0 )); then
  fresh_uav="$("$PYTHON" "$here/uav_worlds.py" --seed "${OBJ_MAP_SEED:-4201}" --count "$uav_worlds" --out "$out/uav-worlds")"
fi

# The planners of an objective: the optimisers seeded from the planner's first path (the default
# warm start) and cold (warm_start=off), OMPL's peers on the additive part, the curved-space peers.
long() { awk "BEGIN { exit !($1 >= 3) }"; }
planners_for() {  # class name limit
  local cls=$1 name=$2 t=$3 list="" o opts=$OPTIMISERS cold_opts=${cold:-$OPTIMISERS}
  has() { [[ ",$groups," == *",$1,"* ]]; }
  if long "$t" && [[ -n $long_optimisers ]]; then opts=$long_optimisers; cold_opts=""; fi
  if has seeded; then for o in $opts; do list+="${list:+,}$o"; done; fi
  if has cold; then for o in $cold_opts; do list+="${list:+,}$o/warm_start=off"; done; fi
  if has ompl; then
    if [[ $quick == 1 ]]; then list+=",InformedRRTstar"; else list+=",InformedRRTstar,BITstar,AITstar"; fi
  fi
  if has curved; then
    [[ $cls == grid && $name == curvature* && -n $dubins ]] && list+=",DubinsRRTstar"
    [[ $cls == uav && -n $owen ]] && list+=",$owen"
  fi
  [[ -n $also ]] && list+=",$also"
  echo "${list#,}"
}
optimisers_only() {
  local list="" o
  for o in $OPTIMISERS; do list+="${list:+,}$o"; done
  echo "$list"
}

soft_terms() {  # a UAV world file's path_objective
  sed -n 's/^path_objective: *"\(.*\)" *$/\1/p' "$1"
}

jobsfile="$out/jobs.txt"; : > "$jobsfile"; : > "$out/cost.txt"
q() { printf '%q' "$1"; }
tag() { local b; b="$(basename "$1")"; b="${b%.map}"; echo "${b%.yaml}"; }
nexp=0
add() {  # part objective scenario spec-or-empty limit planners budget seeds
  local part=$1 obj=$2 scen=$3 spec=$4 t=$5 planners=$6 budget=$7 seeds=$8
  local name="$part-$obj-$(tag "$scen")-${t/./_}s"
  if (( nexp++ % 2 == 1 )); then  # every other experiment lists the planners in reverse (route-study.sh)
    local list rev="" i
    IFS=, read -ra list <<< "$planners"
    for (( i = ${#list[@]} - 1; i >= 0; i-- )); do rev+="${rev:+,}${list[i]}"; done
    planners=$rev name+="-reversed"
  fi
  local dir="$out/$part/$obj"
  mkdir -p "$dir"
  echo "$(q "$bench") --scenario $(q "$scen") ${spec:+--objective $(q "$spec")} --planners $(q "$planners") --runs $seeds --time $t --budget $budget --seed 1 --name $name --out $(q "$dir") --no-db -q > $(q "$dir/$name.stdout") 2>&1" >> "$jobsfile"
  echo "$seeds $t $(awk -F, '{print NF}' <<< "$planners")" >> "$out/cost.txt"
}
for entry in "${OBJECTIVES[@]}"; do
  IFS='|' read -r name cls spec <<< "$entry"
  [[ -z "$objectives" || ",$objectives," == *",$name,"* ]] || continue
  if [[ $cls == grid ]]; then scens="$random_maps $game_maps"; sp=$spec; n=$seeds; else scens=$spec; sp=""; n=$uav_seeds; fi
  # The fresh worlds carry the hard limits; under the soft objective they get its terms instead
  # (the path_objective of uav-limits.yaml, the one source of its weights).
  [[ $name == uav-limits-hard || $name == uav-limits ]] && scens+=" $fresh_uav"
  for s in $scens; do
    ssp=$sp
    [[ $s == */fresh-uav-* ]] && n=$seeds
    [[ $s == */fresh-uav-* && $name == uav-limits ]] && ssp="$(soft_terms "$spec")"
    if [[ ",$parts," == *",time,"* ]]; then
      for t in $limits; do
        m=$n
        [[ $cls == grid ]] && long "$t" && m=$long_seeds
        add time "$name" "$s" "$ssp" "$t" "$(planners_for "$cls" "$name" "$t")" time "$m"
      done
    fi
    if [[ ",$parts," == *",evals,"* ]]; then
      # The equal-evaluation budget: the optimisers only (OMPL's planners count no evaluations),
      # each stopping at --evals evaluations (a 60 s cap that no run should reach).
      add evals "$name" "$s" "$ssp" 60 "$(optimisers_only)" "evals=$evals" "$n"
    fi
  done
done
# Cost: a run takes its limit plus about 0.2 s (Benchmark's checks, the post-run re-check and
# simplification of a copy, the planner's setup); an evals run about 1 s (an estimate).
est=$(awk -v j="$jobs" '{ t = ($2 >= 60) ? 1 : $2; s += $1 * $3 * (t + 0.2) } END { printf "%.0f", s / j }' "$out/cost.txt")
njobs=$(wc -l < "$jobsfile")
echo "objective-study.sh: $njobs experiments, about $est s of wall time on $jobs parallel jobs ($out)"
[[ $estimate == 1 ]] && exit 0

. "$here/study-jobs.sh"
start=$(date +%s)
run_study_jobs "$jobsfile" "$jobs" "$bench" "$out" "$invocation" "$est"
figdir=""
if [[ -n "$results" ]]; then
  results_dir="$(cd "$(dirname "$results")" && pwd)"
  if [[ "$results_dir/$(basename "$results")" == "$root/benchmark/RESULTS.md" ]]; then
    figdir="$root/docs/images"
  else
    figdir="$results_dir"
  fi
fi
"$PYTHON" "$here/../analysis/objective_study.py" --out "$out" --timing "$out/timing.txt" ${results:+--results "$results"} \
  ${figdir:+--figures "$figdir"} $([[ $quick == 1 ]] && echo --quick)
echo "objective-study.sh: done in $(( $(date +%s) - start )) s; report in $out/objective-study.md"
