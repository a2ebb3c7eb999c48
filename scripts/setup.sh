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
# what to build: the workcell program by default (the first command needs nothing else); scripts/test.sh
# asks for everything (SETUP_TARGETS=all: the tests and the benchmarks too)
targets="${SETUP_TARGETS:-workcell}"
# Ninja and ccache when they are installed (scripts/build_tools.sh)
# shellcheck source=scripts/build_tools.sh
source scripts/build_tools.sh
buildTools build
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" "${build_tools[@]}" >/dev/null
fi
echo "setup: building ${targets} into ./build (log: build/build.log)"
# on a terminal, the build's percentage on one line; elsewhere only the lines above and below
progress() {
  if [ -t 1 ]; then
    local last=""
    while IFS= read -r line; do
      printf '%s\n' "$line" >>build/build.log
      if [[ $line =~ ^\[\ *([0-9]+)%\] ]] && [ "${BASH_REMATCH[1]}" != "$last" ]; then
        last=${BASH_REMATCH[1]}
        printf '\rsetup: %3s%% built' "$last"
      fi
    done
    printf '\r\033[K'
  else
    cat >>build/build.log
  fi
}
: >build/build.log
start=$SECONDS
# shellcheck disable=SC2086  # targets is a list
if ! cmake --build build -j"$(nproc)" --target ${targets} 2>&1 | progress; then  # pipefail: the build's status
  grep -E 'error|Error' -A5 build/build.log | head -60 >&2
  echo "setup: the build failed; see build/build.log" >&2
  exit 1
fi
echo "setup: built in $((SECONDS - start)) s"
