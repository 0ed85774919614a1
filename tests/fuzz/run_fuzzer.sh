#!/usr/bin/env bash
# run_fuzzer.sh FUZZER SECONDS CORPUS SEEDS [LIBFUZZER ARGS]: fuzz for SECONDS on CORPUS (created,
# and kept between runs) seeded from SEEDS. A crash leaves crash-* in CORPUS/.. and fails; copy it
# to tests/fuzz/regressions/<target>/ once fixed.
set -euo pipefail
fuzzer="$1" seconds="$2" corpus="$3" seeds="$4"
shift 4
mkdir -p "$corpus"
cd "$(dirname "$corpus")"
# -rss_limit_mb: the readers refuse what would need more; -timeout: a hang is a finding too.
exec "$fuzzer" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
     -print_final_stats=1 "$@" "$corpus" "$seeds"
