#!/usr/bin/env bash
# The test suite against OMPL 2.0.2: builds OMPL once into the cache (scripts/build-ompl2.sh),
# configures and builds the project against it in build-ompl2/, checks that CMake chose that
# OMPL, then runs ctest there (extra arguments go to ctest).
#
# Without the vendored source (../shared/vendor/ompl-2.0.2-src.tar.gz) this step is skipped
# with a message and exit status 0, because the project must build without ../shared; set
# OMPL_MCOA_REQUIRE_OMPL2=1 to make a missing tarball an error instead (exit 1).
# Environment: as build-ompl2.sh (OMPL_MCOA_CACHE, OMPL2_TARBALL, JOBS), plus
# OMPL2_BUILD_DIR (default build-ompl2/ in the checkout) and BUILD_TYPE (default Release).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${OMPL2_BUILD_DIR:-$ROOT/build-ompl2}"
JOBS="${JOBS:-$(nproc 2>/dev/null || echo 2)}"

rc=0
prefix="$("$ROOT/scripts/build-ompl2.sh")" || rc=$?
if [ "$rc" -eq 2 ]; then
  if [ "${OMPL_MCOA_REQUIRE_OMPL2:-0}" = 1 ]; then
    echo "error: OMPL 2.0.2 tests required (OMPL_MCOA_REQUIRE_OMPL2=1) but its source is missing" >&2
    exit 1
  fi
  echo "==> OMPL 2.0.2 tests SKIPPED: its source tarball is missing (see above)" >&2
  exit 0
elif [ "$rc" -ne 0 ]; then
  exit "$rc"
fi

mkdir -p "$BUILD_DIR"
echo "==> configuring and building against OMPL 2.0.2 ($prefix) in $BUILD_DIR ($JOBS jobs)"
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" \
  -DCMAKE_PREFIX_PATH="$prefix" >"$BUILD_DIR/configure.log" 2>&1 ||
  { cat "$BUILD_DIR/configure.log" >&2; exit 1; }
grep "^-- OMPL " "$BUILD_DIR/configure.log"
# CMake must have taken this OMPL, not the system's 1.5.2 (an old cache could point elsewhere).
ompl_dir="$(sed -n 's/^ompl_DIR:[A-Z]*=//p' "$BUILD_DIR/CMakeCache.txt")"
case "$(cd "$ompl_dir" && pwd -P)" in
  "$(cd "$prefix" && pwd -P)"/*) ;;
  *) echo "error: $BUILD_DIR is configured against the OMPL in $ompl_dir, not $prefix;" \
          "remove $BUILD_DIR and run again" >&2
     exit 1 ;;
esac
cmake --build "$BUILD_DIR" -j "$JOBS"

cd "$BUILD_DIR"
ctest --output-on-failure -j "$JOBS" "$@"
