#!/usr/bin/env bash
# The merge step after the array: every shard log of OUT/NAME -> one log OUT/NAME.log in run
# order, then the Planner Arena database OUT/NAME.db (and its PDF plots with PLOT=1) with
# ompl_benchmark_statistics, and the Markdown tables OUT/NAME.md. Queued by submit.sh with
# --dependency=afterok:<array job>, so it only runs when every shard succeeded.
#
#   SRC   the source tree (for benchmark/analysis/merge_logs.py and bench_tables.py)
#   OUT, NAME as for mcoa_benchmark.sbatch; PLOT=1 for the PDF; PYTHON (default /usr/bin/python3)
#
#SBATCH --job-name=mcoa-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%x-%j.out
set -euo pipefail
: "${SRC:?}" "${OUT:?}" "${NAME:?}"
PYTHON="${PYTHON:-/usr/bin/python3}"
plot=()
[[ "${PLOT:-0}" == 1 ]] && plot=(--plot)
"$PYTHON" "$SRC/benchmark/analysis/merge_logs.py" -o "$OUT/$NAME.log" "$OUT/$NAME".runs*-*.log --db "${plot[@]}"
"$PYTHON" "$SRC/benchmark/analysis/bench_tables.py" "$OUT/$NAME.log" --plots "$OUT/plots" > "$OUT/$NAME.md"
echo "merged: $OUT/$NAME.log, tables: $OUT/$NAME.md"
