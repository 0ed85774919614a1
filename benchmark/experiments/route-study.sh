#!/usr/bin/env bash
# The route study of issue 13 ("Evidence"): the MCOA planner alone (no world refiner) against
# the other optimizers through the same planner pipeline, the null optimizer, and OMPL's
# Informed RRT*, RRT* and BIT* and the roadmap the MCOA planner runs beside it (SerialPRMstar), at
# equal wall time, on maps no one tuned on (seeded random block
# maps), the paper's three maps, two game maps (data/maps/hog2-*.map) and the UAV world.
# Every run goes through mcoa_benchmark (ompl::tools::Benchmark logs); route_study.py reads the
# logs (bench_tables.py / ompl_log.py) and writes the tables, the anytime plot and the ablation.
# Every other experiment lists the planners in reverse order (its files end in -reversed), so
# that the order a process runs them in is counterbalanced across the maps.
#
#   benchmark/experiments/route-study.sh [--quick] [--build DIR] [--out DIR] [--jobs N] [--seeds N]
#                            [--long-seeds N] [--maps N] [--limits "0.1 0.3 1 3"]
#                            [--parts main,ablation] [--results FILE] [--estimate]
#
#   --quick       a small version (2 small random maps and grid20, 3 planners, 0.1 s, 2 seeds,
#                 a 2-variant ablation): well under a minute on 2 cores; ctest runs it
#   --seeds N     runs (seeds 1..N) per planner, map and limit below 3 s (default 10)
#   --long-seeds N  runs at limits of 3 s and more (default 3: the 3 s column costs 2x the rest)
#   --maps N      random block maps (default 20; 32..128 cells a side, density 0.15..0.35)
#   --long-maps N   random maps also run at limits of 3 s and more (default 6; the paper's, game
#                 and UAV scenarios always are)
#   --ablation-maps N  random maps of the ablation (default 8; plus the game maps), at 1 s
#   --limits L    time limits, seconds (default "0.1 0.3 1 3")
#   --parts P     main (the planner comparison), ablation, or both (default main,ablation)
#   --results F   also replace the route-study block of F (e.g. benchmark/RESULTS.md) and copy
#                 the anytime plot to docs/images/route-study-anytime.png (F = benchmark/RESULTS.md)
#                 or beside F (any other file)
#   --estimate    print the job list's cost (sum of time limits + overhead, / jobs) and stop
# Environment: PYTHON (default /usr/bin/python3), ROUTE_PLANNERS, ROUTE_ABLATION (override the
# planner lists, comma-separated mcoa_benchmark planner specs), ROUTE_MAP_SEED (seed of the
# random maps, default 1: other values give fresh maps never measured before).
set -euo pipefail

# The command as run, with the environment that changes what it measures.
invocation="benchmark/experiments/route-study.sh $*"
for v in ROUTE_PLANNERS ROUTE_ABLATION ROUTE_MAP_SEED; do
  [[ -n "${!v:-}" ]] && invocation="$v=${!v} $invocation"
done
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
PYTHON="${PYTHON:-/usr/bin/python3}"
quick=0; build="$root/build"; out=""; jobs="$(nproc 2>/dev/null || echo 2)"
seeds=10; long_seeds=3; nmaps=20; long_maps=6; abl_maps=8; limits="0.1 0.3 1 3"; parts="main,ablation"; results=""; estimate=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) quick=1 ;;
    --build) build="$2"; shift ;;
    --out) out="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    --seeds) seeds="$2"; shift ;;
    --long-seeds) long_seeds="$2"; shift ;;
    --maps) nmaps="$2"; shift ;;
    --long-maps) long_maps="$2"; shift ;;
    --ablation-maps) abl_maps="$2"; shift ;;
    --limits) limits="$2"; shift ;;
    --parts) parts="$2"; shift ;;
    --results) results="$2"; shift ;;
    --estimate) estimate=1 ;;
    -h|--help) sed -n '2,30p' "$0"; exit 0 ;;
    *) echo "route-study.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
study_prog=route-study.sh
source "$here/study-args.sh"
check_counts "$seeds" "$long_seeds" "$nmaps" "$jobs" "$long_maps" "$abl_maps"
check_one_of --parts "$parts" main ablation
check_limits "$limits"
build="$(cd "$build" && pwd)"
bench="$build/benchmark/mcoa_benchmark"
mapgen="$build/benchmark/mcoa_route_maps"
for exe in "$bench" "$mapgen"; do
  [[ -x "$exe" ]] || { echo "route-study.sh: $exe is missing: cmake --build $build --target mcoa_benchmark mcoa_route_maps" >&2; exit 1; }
done

# The ablation: each switch of the MCOA planner alone (see docs/planner.md: the warm start, its
# roadmap seed, local refinement, the co-planners together and one at a time, the restarts' new
# routes, the seed box), the null optimizer and one iteration in the same pipeline, MCOA's three strategies one
# at a time, COA = MCOA with all three off.
ABLATION_DEFAULT="MCOA,MCOA/warm_start=off,MCOA/warm_start_roadmap=0,MCOA/local_refinement=0,MCOA/co_planner=off,MCOA/co_planner=InformedRRTstar,MCOA/co_planner=SerialPRMstar,MCOA/restart_planner=0,MCOA/seed_box=0,MCOA/iterations=1,Random,MCOA/opposition=off,MCOA/centroid=0,MCOA/competition=0,COA"
if [[ $quick == 1 ]]; then
  out="${out:-$root/results/route-quick}"
  seeds=2; long_seeds=2; nmaps=2; limits="0.1"
  map_args=(--min-size 32 --max-size 40)
  PLANNERS="${ROUTE_PLANNERS:-MCOA,Random,RRTstar}"
  ABLATION="${ROUTE_ABLATION:-MCOA,MCOA/iterations=1}"
  paper_maps="grid20"; game_maps=""; uav=""
  abl_limits="0.1"
else
  out="${out:-$root/results/route-study}"
  map_args=()
  PLANNERS="${ROUTE_PLANNERS:-MCOA,COA,GWO,PSO,Random,InformedRRTstar,RRTstar,BITstar,SerialPRMstar}"
  ABLATION="${ROUTE_ABLATION:-$ABLATION_DEFAULT}"
  paper_maps="grid20 grid40 grid60"; game_maps="$(ls "$root"/data/maps/hog2-*.map)"; uav="uav"
  abl_limits="1"
fi
mkdir -p "$out"
out="$(cd "$out" && pwd)"
"$mapgen" --count "$nmaps" --seed "${ROUTE_MAP_SEED:-1}" "${map_args[@]}" --out "$out/maps" > /dev/null
random_maps="$(ls "$out"/maps/random-*.map)"

jobsfile="$out/jobs.txt"; : > "$jobsfile"
q() { printf '%q' "$1"; }
tag() { local b; b="$(basename "$1")"; echo "${b%.map}"; }
long() { awk "BEGIN { exit !($1 >= 3) }"; }
# One experiment per (part, scenario, limit): all planners of the part, seeds 1..n. Every other
# experiment runs the planners in reverse order (its name ends in -reversed): an A/A test (one
# configuration under two names, 2026-12-17) once gave the planner listed second shorter paths
# at 1 s in 58 pairs against 23 (p = 0.0035); rerun with the reversal, p = 0.41 (RESULTS.md,
# "Narrow passages"). Chance or drift, the order no longer decides it.
nexp=0
add() {  # part scenario limit planners
  local part=$1 scen=$2 t=$3 planners=$4 n=$seeds
  long "$t" && n=$long_seeds
  local name="$part-$(tag "$scen")-${t/./_}s"
  if (( nexp++ % 2 == 1 )); then
    local list rev="" i
    IFS=, read -ra list <<< "$planners"
    for (( i = ${#list[@]} - 1; i >= 0; i-- )); do rev+="${rev:+,}${list[i]}"; done
    planners=$rev name+="-reversed"
  fi
  mkdir -p "$out/$part"
  echo "$(q "$bench") --scenario $(q "$scen") --planners $(q "$planners") --runs $n --time $t --budget time --seed 1 --name $name --out $(q "$out/$part") --no-db -q > $(q "$out/$part/$name.stdout") 2>&1" >> "$jobsfile"
  echo "$n $t $(awk -F, '{print NF}' <<< "$planners")" >> "$out/cost.txt"
}
: > "$out/cost.txt"
first() { head -n "$1" <<< "$2"; }
if [[ ",$parts," == *",main,"* ]]; then
  for t in $limits; do
    maps="$random_maps"
    long "$t" && maps="$(first "$long_maps" "$random_maps")"
    for s in $maps $paper_maps $game_maps $uav; do add main "$s" "$t" "$PLANNERS"; done
  done
fi
if [[ ",$parts," == *",ablation,"* ]]; then
  for t in $abl_limits; do
    for s in $(first "$abl_maps" "$random_maps") $game_maps; do add ablation "$s" "$t" "$ABLATION"; done
  done
fi
# Cost: every run takes its limit plus about 0.15 s (Benchmark's 0.1 s termination check, the
# post-run re-check and simplification of a copy, the planner's setup), measured on this study.
est=$(awk -v j="$jobs" '{ s += $1 * $3 * ($2 + 0.15) } END { printf "%.0f", s / j }' "$out/cost.txt")
njobs=$(wc -l < "$jobsfile")
echo "route-study.sh: $njobs experiments, about $est s of wall time on $jobs parallel jobs ($out)"
[[ $estimate == 1 ]] && exit 0

. "$here/study-jobs.sh"
start=$(date +%s)
run_study_jobs "$jobsfile" "$jobs" "$build/benchmark/mcoa_benchmark" "$out" "$invocation" "$est"
# With --results the anytime plot is copied and linked: into docs/images for the repository's
# benchmark/RESULTS.md, else beside the results file (a scratch file, e.g. the tests' in the
# build folder, must never overwrite the repository's plot).
figure=""
if [[ -n "$results" ]]; then
  results_dir="$(cd "$(dirname "$results")" && pwd)"
  if [[ "$results_dir/$(basename "$results")" == "$root/benchmark/RESULTS.md" ]]; then
    figure="$root/docs/images/route-study-anytime.png"
  else
    figure="$results_dir/route-study-anytime.png"
  fi
fi
"$PYTHON" "$here/../analysis/route_study.py" --out "$out" --timing "$out/timing.txt" ${results:+--results "$results"} \
  ${figure:+--figure "$figure"} $([[ $quick == 1 ]] && echo --quick)
echo "route-study.sh: done in $(( $(date +%s) - start )) s; report in $out/route-study.md"
