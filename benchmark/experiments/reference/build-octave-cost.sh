#!/usr/bin/env bash
# Builds paper_cost_oct.oct (the port's paper UAV cost for Octave, see paper_cost_oct.cc) into
# OUT from a configured build tree. Needs Debian's liboctave-dev (mkoctfile).
#   benchmark/experiments/reference/build-octave-cost.sh BUILD_DIR OUT_DIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$(cd "$1" && pwd)"; out="$2"; mkdir -p "$out"
command -v mkoctfile > /dev/null || { echo "mkoctfile is missing: apt-get install liboctave-dev" >&2; exit 1; }
cd "$out"
mkoctfile -O2 -std=c++17 -I"$here/../../../include" -I/usr/include/eigen3 "$here/paper_cost_oct.cc" \
  "$build/src/worlds/uav/libompl_mcoa_uav.a" "$build/src/planners/libompl_mcoa_planners.a" \
  "$build/src/optim/libompl_mcoa_optim.a" $(ls "$build"/src/ompl/libompl_mcoa_ompl.a 2>/dev/null) \
  -lompl -lfcl -lccd -lpng -lyaml-cpp -o paper_cost_oct.oct
echo "built $out/paper_cost_oct.oct"
