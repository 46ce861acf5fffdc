#!/usr/bin/env bash
# Installs what the build needs (Debian 12 packages, only when missing), then configures and
# builds towtank with -j2 into $BUILD_DIR (default: build/). Safe to run again.
#   BUILD_DIR=build-debug BUILD_TYPE=Debug scripts/setup.sh
#   SANITIZE=ON scripts/setup.sh            # AddressSanitizer + UndefinedBehaviorSanitizer
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD_DIR=${BUILD_DIR:-build}
BUILD_TYPE=${BUILD_TYPE:-Release}
SANITIZE=${SANITIZE:-OFF}

# The libraries of the design (../shared/design/BUILD-NOTES.md), the build tools, and what the
# tests use to check output the way users open it (VTK's Python readers, as in ParaView), and
# gnuplot for the PNG plots of motion and wave records.
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libopenmpi-dev openmpi-bin libhdf5-openmpi-dev libboost-dev libnanoflann-dev
  libspdlog-dev catch2 libhypre-dev libyaml-cpp-dev libcli11-dev libmuparser-dev
  python3 python3-vtk9 gnuplot-nox
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" -DTOWTANK_SANITIZE="$SANITIZE"
cmake --build "$BUILD_DIR" -j2
echo "setup: built $BUILD_DIR/solver/towtank ($BUILD_TYPE)"
