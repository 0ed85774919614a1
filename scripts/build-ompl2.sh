#!/usr/bin/env bash
# Build OMPL 2.0.2 once from the vendored source into a cache folder OUTSIDE the clone, and print
# the install prefix on stdout (everything else goes to stderr).
#
#   scripts/build-ompl2.sh            # build if needed, print the prefix
#
# Reused when present: the prefix holds a stamp (the tarball's checksum and the configure options)
# and libompl.so.2.0.2; if either is missing or different, the prefix is rebuilt from scratch.
# Only the library is built: no demos, tests, Python bindings or VAMP, and the optional packages
# OMPL would auto-detect (FLANN, Triangle, Spot, Python, Doxygen, yaml-cpp) are switched off so the
# result does not depend on what else happens to be installed. The sources of ompl::multilevel
# (48 of OMPL's 251 files; this project uses none of it, and nothing else in OMPL needs it) are
# left out of the library to save build time; its headers are installed as usual. An interrupted
# build resumes in its build folder when the tarball and options are the same.
#
# Environment:
#   OMPL_MCOA_CACHE  cache root (default ${XDG_CACHE_HOME:-$HOME/.cache}/ompl-mcoa);
#                    OMPL goes to $OMPL_MCOA_CACHE/ompl-2.0.2
#   OMPL2_TARBALL    the source tarball (default: ../shared/vendor/ompl-2.0.2-src.tar.gz beside the
#                    clone, or beside the main checkout when this is a git worktree)
#   JOBS             parallel compile jobs (default: nproc)
#
# Exit status: 0 built or reused; 2 the tarball is missing (message on stderr; callers that treat
# OMPL 2 as optional skip on 2); 1 anything else (the tail of the build log is shown).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OMPL2_VERSION=2.0.2
CACHE="${OMPL_MCOA_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/ompl-mcoa}"
PREFIX="$CACHE/ompl-$OMPL2_VERSION"
JOBS="${JOBS:-$(nproc 2>/dev/null || echo 2)}"

log() { echo "==> [ompl $OMPL2_VERSION] $*" >&2; }

find_tarball() {
  if [ -n "${OMPL2_TARBALL:-}" ]; then echo "$OMPL2_TARBALL"; return; fi
  local name="shared/vendor/ompl-$OMPL2_VERSION-src.tar.gz" common
  local candidates=("$ROOT/../$name")
  # In a git worktree ../shared sits beside the main checkout, not beside the worktree.
  if common="$(git -C "$ROOT" rev-parse --path-format=absolute --git-common-dir 2>/dev/null)"; then
    candidates+=("$(dirname "$common")/../$name")
  fi
  for c in "${candidates[@]}"; do
    if [ -f "$c" ]; then echo "$(cd "$(dirname "$c")" && pwd)/$(basename "$c")"; return; fi
  done
  echo "$ROOT/../$name"
}

TARBALL="$(find_tarball)"
if [ ! -f "$TARBALL" ]; then
  log "source tarball not found: $TARBALL (set OMPL2_TARBALL to use another copy)" >&2
  exit 2
fi

CONFIGURE_ARGS=(
  -DCMAKE_BUILD_TYPE=Release
  -DOMPL_BUILD_DEMOS=OFF -DOMPL_BUILD_TESTS=OFF
  -DOMPL_BUILD_PYTHON_BINDINGS=OFF -DOMPL_BUILD_VAMP=OFF
  -DCMAKE_DISABLE_FIND_PACKAGE_flann=ON -DCMAKE_DISABLE_FIND_PACKAGE_Triangle=ON
  -DCMAKE_DISABLE_FIND_PACKAGE_spot=ON -DCMAKE_DISABLE_FIND_PACKAGE_Python=ON
  -DCMAKE_DISABLE_FIND_PACKAGE_Doxygen=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON
)
TRIM="without multilevel/*.cpp"
STAMP="$PREFIX/.ompl-mcoa-stamp"
want_stamp="$(sha256sum "$TARBALL" | cut -d' ' -f1) ${CONFIGURE_ARGS[*]} $TRIM"

cached() {
  [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$want_stamp" ] &&
    [ -e "$PREFIX/lib/libompl.so.$OMPL2_VERSION" ] && [ -f "$PREFIX/share/ompl/cmake/omplConfig.cmake" ]
}

mkdir -p "$CACHE"
# One build at a time per cache (two checkouts may share it); the others wait, then reuse it.
exec 9>"$CACHE/ompl-$OMPL2_VERSION.lock"
flock 9

if cached; then
  log "reusing $PREFIX"
  echo "$PREFIX"
  exit 0
fi

SRC="$CACHE/ompl-$OMPL2_VERSION-src"
BUILD="$CACHE/ompl-$OMPL2_VERSION-build"
LOG="$CACHE/ompl-$OMPL2_VERSION-build.log"
BUILD_STAMP="$BUILD/.ompl-mcoa-options"
if [ -f "$BUILD_STAMP" ] && [ "$(cat "$BUILD_STAMP")" = "$want_stamp" ] && [ -f "$SRC/CMakeLists.txt" ]; then
  log "resuming the build in $BUILD ($JOBS jobs, log: $LOG)"
else
  log "building from $TARBALL into $PREFIX ($JOBS jobs, log: $LOG)"
  rm -rf "$SRC" "$BUILD" "$PREFIX"
  mkdir -p "$SRC" "$BUILD"
  tar -xzf "$TARBALL" -C "$SRC" --strip-components=1
  # Leave ompl::multilevel's sources out of the library (see the top); if OMPL's source list
  # reads differently, build everything rather than guess.
  if grep -q ' multilevel/\*\.cpp' "$SRC/src/ompl/CMakeLists.txt"; then
    sed -i 's| multilevel/\*\.cpp||' "$SRC/src/ompl/CMakeLists.txt"
  else
    log "warning: multilevel/*.cpp not found in OMPL's source list; building all of OMPL"
  fi
  echo "$want_stamp" >"$BUILD_STAMP"
fi

launcher=()
if [ -n "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ]; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="$CMAKE_CXX_COMPILER_LAUNCHER")
fi
start=$(date +%s)
# A line of progress a minute, so that a long silent step does not look hung.
( while sleep 60; do log "$(( ($(date +%s) - start) / 60 )) min: $(tail -n 1 "$LOG" 2>/dev/null | cut -c1-100)"; done ) &
heartbeat=$!
trap 'kill "$heartbeat" 2>/dev/null || true' EXIT
if ! { cmake -S "$SRC" -B "$BUILD" -DCMAKE_INSTALL_PREFIX="$PREFIX" "${CONFIGURE_ARGS[@]}" "${launcher[@]}" &&
       cmake --build "$BUILD" -j "$JOBS" &&
       cmake --install "$BUILD"; } >"$LOG" 2>&1; then
  tail -n 40 "$LOG" >&2
  log "build FAILED (full log: $LOG)"
  exit 1
fi
kill "$heartbeat" 2>/dev/null || true
echo "$want_stamp" >"$STAMP"
rm -rf "$SRC" "$BUILD"
log "built and installed in $(( $(date +%s) - start )) s"
echo "$PREFIX"
