#!/usr/bin/env bash
# Sets up a Debian 12 machine for workcell and builds it: installs the Debian packages that are missing
# (nothing else is downloaded), configures and builds into ./build. Safe to run again; quick when all is there.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libtinyxml2-dev libpugixml-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libglpk-dev
  libmujoco-dev libeigen3-dev liburdfdom-dev libosmesa6-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  libcpp-httplib-dev
  libompl-dev libassimp-dev
)

# shellcheck source=scripts/packages.sh
source scripts/packages.sh
installMissing setup "${packages[@]}"

build_type="${BUILD_TYPE:-Release}"
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
fi
echo "setup: building into ./build (log: build/build.log)"
if ! cmake --build build -j"$(nproc)" >build/build.log 2>&1; then
  grep -E 'error|Error' -A5 build/build.log | head -60 >&2
  echo "setup: the build failed; see build/build.log" >&2
  exit 1
fi
