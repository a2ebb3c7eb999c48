#!/usr/bin/env bash
# Checks that workcell is a package a C++ user can depend on: builds the MuJoCo-free core into
# ./build-consumer/core, installs it into a fresh temporary prefix, builds tests/consumer against that
# prefix with find_package(workcell CONFIG REQUIRED), runs it, and prints one line with the result.
# CONSUMER_FULL=1 also checks a full install (WORKCELL_WITH_SIM=ON, ./build-consumer/full): slower.
# Writes nothing outside ./build-consumer and the temporary folder, which it removes at the end.
set -euo pipefail
cd "$(dirname "$0")/.."

root="build-consumer"
jobs=${CONSUMER_JOBS:-2}
full=${CONSUMER_FULL:-0}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/workcell-consumer.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$root"
src=$(pwd -P)
# Ninja and ccache when they are installed: with ccache, the objects ./build already has are lookups
# shellcheck source=scripts/build_tools.sh
source scripts/build_tools.sh

# until the top-level CMakeLists.txt includes cmake/install.cmake, include it at the end of its
# configure through a project hook (install.cmake is include_guard'ed, so both at once are harmless)
hook=(-UCMAKE_PROJECT_workcell_INCLUDE)
if ! grep -q '^[^#]*include(.*cmake/install\.cmake' CMakeLists.txt; then
  printf 'cmake_language(DEFER DIRECTORY "%s" CALL include "%s/cmake/install.cmake")\n' "$src" "$src" >"$tmp/hook.cmake"
  hook=(-DCMAKE_PROJECT_workcell_INCLUDE="$tmp/hook.cmake")
fi

fail() {  # fail VARIANT WHAT: prints the end of the log and stops
  echo "consumer: $1: $2; see $log" >&2
  grep -E 'error:|CMake Error|\*\*\*' -A6 "$log" | head -40 >&2 || true
  exit 1
}

# check VARIANT SIM(ON|OFF) [-DCONSUMER_FULL=ON]: build, install, consume, run
check() {
  local variant=$1 sim=$2 consumer_flags=${3:-}
  local build=$root/$variant prefix=$tmp/$variant/prefix consumer=$tmp/$variant/consumer
  log=$root/$variant.log
  local start=$SECONDS
  : >"$log"
  buildTools "$build"
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DWORKCELL_WITH_SIM="$sim" \
    -DWORKCELL_BUILD_TESTS=OFF -DWORKCELL_BUILD_BENCH=OFF -DWORKCELL_BUILD_FUZZERS=OFF \
    -DCMAKE_INSTALL_PREFIX="$prefix" "${hook[@]}" "${build_tools[@]}" >>"$log" 2>&1 || fail "$variant" "configure failed"
  cmake --build "$build" -j"$jobs" >>"$log" 2>&1 || fail "$variant" "build failed"
  local built=$((SECONDS - start))
  cmake --install "$build" --prefix "$prefix" >>"$log" 2>&1 || fail "$variant" "install failed"

  # what a user gets: the package, the headers, the program, the data, the documents
  local cmakedir
  cmakedir=$(dirname "$(find "$prefix" -name workcellConfig.cmake -print -quit)")
  for f in "$cmakedir/workcellConfigVersion.cmake" "$cmakedir/workcellTargets.cmake" \
           "$prefix/include/workcell/version.hpp" "$prefix/include/workcell/episode/run.hpp" \
           "$prefix/bin/workcell" "$prefix/share/workcell/models/workcell.xml" \
           "$prefix/share/workcell/jobs/kitting/job.yaml" "$prefix/share/doc/workcell/README.md" \
           "$prefix/share/doc/workcell/LICENSE"; do
    [[ -e $f ]] || { echo "missing after install: $f" >>"$log"; fail "$variant" "incomplete install"; }
  done
  if [[ $sim == ON ]]; then
    for f in "$cmakedir/workcellSimTargets.cmake" "$prefix/include/workcell/render/renderer.hpp" \
             "$prefix/include/workcell/sim/scene.hpp"; do
      [[ -e $f ]] || { echo "missing after install: $f" >>"$log"; fail "$variant" "incomplete install"; }
    done
  fi
  # the installed interface must not point back into the source or build tree
  local leaks
  if leaks=$(grep -rn -F "$src" "$cmakedir"); then
    echo "$leaks" >>"$log"
    echo "$leaks" | sed "s|^$prefix/||" | head -5 >&2
    fail "$variant" "the installed CMake files name the source tree"
  fi
  "$prefix/bin/workcell" --version >>"$log" 2>&1 || fail "$variant" "the installed workcell --version failed"

  # the consumer, found through CMAKE_PREFIX_PATH only
  # shellcheck disable=SC2086
  cmake -S tests/consumer -B "$consumer" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF $consumer_flags >>"$log" 2>&1 || fail "$variant" "the consumer's configure failed"
  grep -q "^workcell_DIR:PATH=$prefix/" "$consumer/CMakeCache.txt" || fail "$variant" "the consumer found another workcell"
  cmake --build "$consumer" -j"$jobs" >>"$log" 2>&1 || fail "$variant" "the consumer's build failed"
  local out
  out=$("$consumer/consumer" 2>&1) || { echo "$out" >>"$log"; fail "$variant" "the consumer failed: $out"; }
  if [[ -n $consumer_flags ]]; then
    local sim_out
    sim_out=$(cd "$tmp" && "$consumer/consumer_sim" 2>&1) ||
      { echo "$sim_out" >>"$log"; fail "$variant" "consumer_sim failed"; }
    out="$out; consumer_sim: ${sim_out#*: }"
  fi
  echo "consumer: $variant install OK: $out (build ${built} s, total $((SECONDS - start)) s)"
}

check core OFF
if [[ $full == 1 ]]; then
  check full ON -DCONSUMER_FULL=ON
fi
