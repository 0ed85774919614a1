#!/usr/bin/env bash
# benchmark/run-all.sh --quick into a scratch directory, then checks that the generated report
# has its five sections, tables and databases. Usage: check_quick.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$1 build=$2 work=$3
rm -rf "$work"
"$src/benchmark/run-all.sh" --quick --build "$build" --out "$work" --jobs 2 > "$work.txt" 2>&1 || { cat "$work.txt"; exit 1; }
report="$work/RESULTS.md"
fail=0
for s in "## 1. " "## 2. " "## 3. " "## 4. " "## 5. " "| MCOA |" "p (MCOA vs)" "<!-- END benchmark/run-all.sh -->"; do
  grep -qF -- "$s" "$report" || { echo "FAIL: '$s' missing from $report"; fail=1; }
done
if command -v ompl_benchmark_statistics > /dev/null; then
  for db in "$work"/grid20-meta/grid20-meta.db "$work"/uav-0_1s/uav-0_1s.db; do
    [[ -s "$db" ]] || { echo "FAIL: $db missing"; fail=1; }
  done
fi
ls "$work"/plots/*.png > /dev/null || { echo "FAIL: no plots"; fail=1; }
# The generated block is replaced, not appended, on a second report.
n=$(grep -c "BEGIN benchmark/run-all.sh" "$report")
[[ $n == 1 ]] || { echo "FAIL: $n generated blocks"; fail=1; }
[[ $fail == 0 ]] && echo "run-all.sh --quick: report complete ($report)"
exit $fail
