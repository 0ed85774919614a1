#!/usr/bin/env bash
# Set up (packages, configure, build), then plan with MCOA in the paper's UAV world: prints the
# result and writes a picture (top view, side profile, convergence) to out/mcoa-uav.png.
# Extra arguments go to mcoa_plan (e.g. --planner RRTstar, --scenario grid40, --seed 7).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
mkdir -p "$ROOT/out"
PICTURE="${PICTURE:-$ROOT/out/mcoa-uav.png}"
echo "==> mcoa_plan --plot $PICTURE $*"
"$BUILD_DIR/apps/mcoa_plan" --plot "$PICTURE" "$@"
echo "==> picture: $PICTURE"
