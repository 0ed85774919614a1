#!/usr/bin/env bash
# Set up (packages, configure, build), then run MCOA on the default scenario and print the result.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
"$BUILD_DIR/demos/mcoa_demo" "$@"
