#!/usr/bin/env bash
# Fuzz every libFuzzer target (the map/image reader, the world-file reader, the .scen reader,
# parameter parsing and the programs' option parsing) for SECONDS each:
#   ./scripts/fuzz.sh SECONDS [CTEST ARGS]      e.g. ./scripts/fuzz.sh 600 -R fuzz.world
# Builds the AddressSanitizer + UBSan tree (build-asan/, as run-tests.sh --sanitize) and runs
# ctest's label fuzz there with that duration. The corpora grow in build-asan/tests/fuzz/corpus-*;
# a crash leaves crash-*/timeout-*/oom-* in build-asan/tests/fuzz/ and fails the test: fix it,
# then add the input to tests/fuzz/regressions/<target>/ (replayed by every build's tests).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SECONDS_EACH="${1:?usage: scripts/fuzz.sh SECONDS [CTEST ARGS]}"
shift
case "$SECONDS_EACH" in ''|*[!0-9]*) echo "error: SECONDS must be a positive integer, got '$SECONDS_EACH'" >&2; exit 2 ;; esac
OMPL_MCOA_FUZZ_SECONDS="$SECONDS_EACH" exec nice -n 10 "$ROOT/scripts/run-tests.sh" --sanitize -L fuzz "$@"
