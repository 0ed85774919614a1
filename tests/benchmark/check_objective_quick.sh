#!/usr/bin/env bash
# benchmark/experiments/objective-study.sh --quick into a scratch directory (about 20 s), then
# checks that the report has the verdict tables, a planner table with every run counted, the
# equal-evaluation part, an anytime plot per objective and a class for the fresh UAV world, that
# the fresh worlds are the same for one seed, and that its block replaces (not appends to) an
# earlier one.
# Usage: check_objective_quick.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$1 build=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
results="$work/RESULTS.md"
printf '# kept above\n\n<!-- BEGIN benchmark/experiments/objective-study.sh -->\nstale\n<!-- END benchmark/experiments/objective-study.sh -->\n\n# kept below\n' > "$results"
"$src/benchmark/experiments/objective-study.sh" --quick --uav-worlds 1 --build "$build" --out "$work/out" --jobs 2 --results "$results" > "$work/log.txt" 2>&1 \
  || { cat "$work/log.txt"; exit 1; }
report="$work/out/objective-study.md"
fail=0
for s in "## Path objectives (issue 25)" "### MCOA against the best OMPL planner" "| curvature-hard | random | 0.1 s |" \
         "| uav-limits-hard | uav | 0.1 s |" "| uav-limits-hard | fresh-uav | 0.1 s |" "### MCOA against CMA-ES and STOMP" "| STOMP |" "#### curvature-hard, random, 0.1 s" \
         "### Equal evaluations" "term curvature" "max curvature" "AOL" "min clearance"; do
  grep -qF -- "$s" "$report" || { echo "FAIL: '$s' missing from $report"; fail=1; }
done
# OMPL >= 1.7 only (its Dubins space; OmplCompat.h).
if "$build/benchmark/mcoa_benchmark" --list | grep -q '^DubinsRRTstar'; then
  grep -qF -- "| DubinsRRTstar |" "$report" || { echo "FAIL: '| DubinsRRTstar |' missing from $report"; fail=1; }
fi
for o in curvature-hard uav-limits-hard; do
  [[ -s "$work/out/anytime-$o.png" ]] || { echo "FAIL: no anytime plot for $o"; fail=1; }
  [[ -s "$work/objective-study-anytime-$o.png" ]] || { echo "FAIL: no anytime plot beside $results for $o"; fail=1; }
done
# Every run is counted: 2 seeds per planner and cell.
rows=$(grep -cE "^\| (MCOA|STOMP|InformedRRTstar) \| [0-9]/2 \|" "$report" || true)
[[ "$rows" == 9 ]] || { echo "FAIL: $rows planner rows with 2 runs each in the time part, expected 9"; fail=1; }
# The fresh UAV worlds: the same for one world seed (OBJ_MAP_SEED, default 4201), others for another.
gen="$src/benchmark/experiments/uav_worlds.py"
/usr/bin/python3 "$gen" --seed 4201 --count 1 --out "$work/again" > /dev/null
/usr/bin/python3 "$gen" --seed 4202 --count 1 --out "$work/other" > /dev/null
cmp -s "$work/out/uav-worlds/fresh-uav-01.yaml" "$work/again/fresh-uav-01.yaml" || { echo "FAIL: world seed 4201 gave another world"; fail=1; }
cmp -s "$work/again/fresh-uav-01.yaml" "$work/other/fresh-uav-01.yaml" && { echo "FAIL: world seeds 4201 and 4202 gave the same world"; fail=1; }
# Under the soft objective the fresh worlds are planned with uav-limits.yaml's soft terms, the
# paper-derived world with its own (the plan only: --estimate runs nothing).
"$src/benchmark/experiments/objective-study.sh" --estimate --objectives uav-limits --uav-worlds 1 --maps 1 \
  --build "$build" --out "$work/soft" > /dev/null 2>&1 || { echo "FAIL: the soft plan did not build"; fail=1; }
soft="$(sed -n 's/^path_objective: *"\(.*\)" *$/\1/p' "$src/data/worlds/uav-limits.yaml")"
grep -qF "fresh-uav-01.yaml --objective $soft " "$work/soft/jobs.txt" ||
  { echo "FAIL: the fresh world is not planned with the soft terms '$soft'"; fail=1; }
grep -qF "uav-limits.yaml  --planners" "$work/soft/jobs.txt" ||
  { echo "FAIL: uav-limits.yaml is not planned with its own objective"; fail=1; }
grep -qF "stale" "$results" && { echo "FAIL: the old block was not replaced"; fail=1; }
for s in "# kept above" "# kept below" "## Path objectives (issue 25)"; do
  grep -qF -- "$s" "$results" || { echo "FAIL: '$s' missing from $results"; fail=1; }
done
[[ $(grep -c "BEGIN benchmark/experiments/objective-study.sh" "$results") == 1 ]] || { echo "FAIL: not exactly one block"; fail=1; }
[[ $fail == 0 ]] && echo "objective-study.sh --quick: report complete ($report)"
exit $fail
