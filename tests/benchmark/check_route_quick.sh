#!/usr/bin/env bash
# benchmark/experiments/route-study.sh --quick into a scratch directory, then checks that the report has the
# grid table with success and p-values, the ablation table and the anytime plot, and that the
# generated block replaces (not appends to) an earlier one.
# Usage: check_route_quick.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$1 build=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
results="$work/RESULTS.md"
printf '# kept above\n\n<!-- BEGIN benchmark/experiments/route-study.sh (old) -->\nstale\n<!-- END benchmark/experiments/route-study.sh -->\n\n# kept below\n' > "$results"
"$src/benchmark/experiments/route-study.sh" --quick --build "$build" --out "$work/out" --jobs 2 --results "$results" > "$work/log.txt" 2>&1 \
  || { cat "$work/log.txt"; exit 1; }
report="$work/out/route-study.md"
fail=0
for s in "## Route study" "Time limit 0.1 s" "| MCOA | " "| Random | " "| RRTstar | " "p (MCOA vs)" "success" \
         "### Ablation" "| 0.1 s | MCOA(iterations=1) |" "Anytime plot"; do
  grep -qF -- "$s" "$report" || { echo "FAIL: '$s' missing from $report"; fail=1; }
done
[[ -s "$work/out/anytime.png" ]] || { echo "FAIL: no anytime plot"; fail=1; }
# A results file outside the repository gets the plot beside it, never the repository's copy.
[[ -s "$work/route-study-anytime.png" ]] || { echo "FAIL: no anytime plot beside $results"; fail=1; }
grep -qF "](route-study-anytime.png)" "$results" || { echo "FAIL: $results does not link the plot beside it"; fail=1; }
[[ $(ls "$work"/out/maps/random-*.map | wc -l) == 2 ]] || { echo "FAIL: expected 2 random maps"; fail=1; }
# Every main-part run is counted: 3 scenarios x 2 seeds = 6 runs per planner, 3 planners.
rows=$(grep -cE "^\| (MCOA|Random|RRTstar) \| [0-9]+/6 \|" "$report" || true)
[[ "$rows" == 3 ]] || { echo "FAIL: $rows planner rows with 6 runs each, expected 3"; fail=1; }
# The timing line names the revision the binaries print (mcoa_benchmark --version); built from a
# git checkout, that is a revision, not "unknown".
rev=$("$build/benchmark/mcoa_benchmark" --version | sed -n 's/.*revision \([^,]*\),.*/\1/p')
[[ -n "$rev" ]] || { echo "FAIL: mcoa_benchmark --version names no revision"; fail=1; }
if git -C "$src" rev-parse --git-dir >/dev/null 2>&1 && [[ "$rev" == unknown ]]; then
  echo "FAIL: built from a git checkout, yet the revision is unknown"; fail=1
fi
grep -qF "binaries of revision $rev," "$work/out/timing.txt" || { echo "FAIL: timing.txt lacks revision $rev"; fail=1; }
grep -qF "stale" "$results" && { echo "FAIL: the old block was not replaced"; fail=1; }
for s in "# kept above" "# kept below" "## Route study"; do
  grep -qF -- "$s" "$results" || { echo "FAIL: '$s' missing from $results"; fail=1; }
done
[[ $(grep -c "BEGIN benchmark/experiments/route-study.sh" "$results") == 1 ]] || { echo "FAIL: not exactly one block"; fail=1; }
[[ $fail == 0 ]] && echo "route-study.sh --quick: report complete ($report)"
exit $fail
