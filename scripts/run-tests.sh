#!/usr/bin/env bash
# Set up (packages, configure, build), then run the test suite through ctest.
#   ./scripts/run-tests.sh [CTEST ARGS]             default build (build/), every test
#   ./scripts/run-tests.sh --sanitize [CTEST ARGS]  AddressSanitizer + UndefinedBehaviorSanitizer
#       (clang, -O1, build-asan/, no benchmarks): the suite less the install and plot tests,
#       plus the libFuzzer targets' short runs (label fuzz)
#   ./scripts/run-tests.sh --tsan [CTEST ARGS]      ThreadSanitizer (clang, -O1, build-tsan/): only
#       the threaded tests (evaluation threads, planners solving in parallel threads)
# Each mode builds in its own folder; BUILD_DIR overrides it, JOBS the parallelism.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
MODE=default
case "${1:-}" in
  --sanitize) MODE=asan; shift ;;
  --tsan) MODE=tsan; shift ;;
esac

if [ "$MODE" = default ]; then
  "$ROOT/scripts/setup.sh"
  cd "${BUILD_DIR:-$ROOT/build}"
  exec ctest --output-on-failure -j "$JOBS" "$@"
fi

# Sanitizer builds: Debian's clang (and its libFuzzer runtime) on top of the usual packages.
"$ROOT/scripts/setup.sh" --packages-only clang libclang-rt-14-dev
CXX_CLANG="$(command -v clang++ || command -v clang++-14)"
LAUNCHER=()
command -v ccache >/dev/null 2>&1 && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
COMMON=(-DCMAKE_CXX_COMPILER="$CXX_CLANG" "${LAUNCHER[@]}" -DCMAKE_BUILD_TYPE=Sanitize
        -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g1 -fno-omit-frame-pointer" -DOMPL_MCOA_BUILD_BENCHMARKS=OFF)
if [ "$MODE" = asan ]; then
  BUILD_DIR="${BUILD_DIR:-$ROOT/build-asan}"
  FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fsanitize=fuzzer-no-link"
  cmake -S "$ROOT" -B "$BUILD_DIR" "${COMMON[@]}" -DOMPL_MCOA_FUZZ=ON -DOMPL_MCOA_FUZZ_SECONDS="${OMPL_MCOA_FUZZ_SECONDS:-5}" \
        -DCMAKE_CXX_FLAGS="$FLAGS" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
  cmake --build "$BUILD_DIR" -j "$JOBS"
  cd "$BUILD_DIR"
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  exec ctest --output-on-failure -j "$JOBS" -LE "install|plot|slurm" -E "^install\." "$@"
fi

BUILD_DIR="${BUILD_DIR:-$ROOT/build-tsan}"
cmake -S "$ROOT" -B "$BUILD_DIR" "${COMMON[@]}" -DCMAKE_CXX_FLAGS="-fsanitize=thread" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS" --target test_optim_core test_optim_algorithms test_planners_planner \
      test_planners_parallel
cd "$BUILD_DIR"
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}"
exec ctest --output-on-failure -j "$JOBS" \
     -R "ThreadCountDoesNotChangeTheResult|TwoEvaluationThreads|ThreadsGiveTheSameResult|ParallelPlanners" "$@"
