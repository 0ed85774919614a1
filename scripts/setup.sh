#!/usr/bin/env bash
# Shared set-up for run-tests.sh and run-demo.sh: install the Debian packages the project needs
# (only when something is missing), then configure and build into build/.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"

# Everything comes from Debian bookworm's archive.
PACKAGES=(
  build-essential cmake pkg-config clang-format
  libompl-dev ompl-demos libfcl-dev libeigen3-dev libxsimd-dev
  libboost-dev libboost-program-options-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libgtest-dev libbenchmark-dev
  nlohmann-json3-dev libyaml-cpp-dev libpng-dev
  libpagmo-dev
  python3-matplotlib python3-numpy python3-scipy
  python3-dev pybind11-dev python3-pybind11 python3-pytest
  parallel
  slurm-wlm munge
)

# --packages-only [EXTRA...]: install the packages (and the extra ones), do not build.
PACKAGES_ONLY=0
if [ "${1:-}" = "--packages-only" ]; then
  PACKAGES_ONLY=1
  shift
  PACKAGES+=("$@")
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "==> installing missing packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
      echo "error: not root and sudo is not available; install as root: apt-get install ${missing[*]}" >&2
      exit 1
    fi
  fi
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "==> all required packages are installed"
fi

[ "$PACKAGES_ONLY" = 1 ] && exit 0

JOBS="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
echo "==> configuring and building in $BUILD_DIR ($JOBS jobs)"
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS"
