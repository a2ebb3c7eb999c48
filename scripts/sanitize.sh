#!/usr/bin/env bash
# Builds the fast test suite (no MuJoCo) with AddressSanitizer and UndefinedBehaviorSanitizer into
# ./build-asan and runs it with ctest; any finding fails the test that hit it, and so the script.
set -euo pipefail
cd "$(dirname "$0")/.."

build=build-asan
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# -O1 with line tables only (-g1): the sanitizers check the same and still name file:line in their
# reports, and a source compiles in about half the time of RelWithDebInfo's own -O2 -g
opt="-O1 -g1 -DNDEBUG"

mkdir -p "$build"
# Ninja and ccache when they are installed
# shellcheck source=scripts/build_tools.sh
source scripts/build_tools.sh
buildTools "$build"
echo "sanitize: building into ./$build (log: $build/build.log)"
start=$SECONDS
if ! CXXFLAGS="$flags" CFLAGS="$flags" LDFLAGS="-fsanitize=address,undefined" \
    cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$opt" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="$opt" -DWORKCELL_WITH_SIM=OFF -DWORKCELL_BUILD_BENCH=OFF -DWORKCELL_WITH_MPI=OFF \
    "${build_tools[@]}" >"$build/build.log" 2>&1 ||
   ! cmake --build "$build" -j"$(nproc)" >>"$build/build.log" 2>&1; then
  grep -E 'error|Error' -A5 "$build/build.log" | head -60 >&2
  echo "sanitize: the build failed; see $build/build.log" >&2
  exit 1
fi
echo "sanitize: built in $((SECONDS - start)) s"

start=$SECONDS
export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
# a test that hangs fails after 15 minutes instead of holding CI
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 || status=$?
echo "sanitize: tests ran in $((SECONDS - start)) s"
exit "$status"
