#!/usr/bin/env bash
# Fuzzes the two loaders of user files (tree XML, job YAML) with libFuzzer: installs clang when missing,
# builds the targets into ./build-fuzz, runs each for FUZZ_SECONDS (default 60) seconds and prints one line
# per target. Exits 1 on any crash, naming the file that reproduces it (kept in build-fuzz/crashes/).
# Writes nothing outside ./build-fuzz but a temporary folder it removes.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${FUZZ_SECONDS:-60}"
build=build-fuzz

# shellcheck source=scripts/packages.sh
source scripts/packages.sh
installMissing fuzz clang libclang-rt-14-dev

mkdir -p "$build"
# a cache made with another compiler cannot be switched to clang in place
if [ -f "$build/CMakeCache.txt" ] && ! grep -q '^CMAKE_CXX_COMPILER_ID:INTERNAL=Clang\|^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++' \
    "$build/CMakeCache.txt"; then
  rm -rf "$build/CMakeCache.txt" "$build/CMakeFiles"
fi
# Ninja and ccache when they are installed
# shellcheck source=scripts/build_tools.sh
source scripts/build_tools.sh
buildTools "$build"
echo "fuzz: building into ./$build (log: $build/build.log)"
if ! CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWORKCELL_BUILD_FUZZERS=ON \
    -DWORKCELL_WITH_SIM=OFF -DWORKCELL_BUILD_TESTS=OFF -DWORKCELL_BUILD_BENCH=OFF "${build_tools[@]}" \
    >"$build/build.log" 2>&1 ||
   ! cmake --build "$build" -j"$(nproc)" --target workcell_fuzz_tree workcell_fuzz_job >>"$build/build.log" 2>&1; then
  grep -E 'error|Error' -A5 "$build/build.log" | head -60 >&2
  echo "fuzz: the build failed; see $build/build.log" >&2
  exit 1
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$build/crashes"

# runs one target on a fresh corpus: the seeds of fuzz/corpus/NAME plus the shipped jobs' FILE
run() {
  local target="$1" name="$2" file="$3" max_len="$4"
  local corpus="$tmp/corpus-$name" log="$build/$target.log"
  mkdir -p "$corpus"
  cp fuzz/corpus/"$name"/* "$corpus"/
  for f in jobs/*/"$file"; do
    [ -f "$f" ] && cp "$f" "$corpus/$(basename "$(dirname "$f")")-$file"
  done
  local rc=0
  # the job file leaves no trace outside build-fuzz: artifacts go to build-fuzz/crashes, new inputs to tmp
  "$build/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len="$max_len" \
    -dict="fuzz/$name.dict" -artifact_prefix="$build/crashes/$target-" -print_final_stats=1 \
    "$corpus" >"$log" 2>&1 || rc=$?
  local runs cov
  runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || true)"
  if [ "$rc" -eq 0 ]; then
    echo "fuzz: $target: ${runs:-?} runs, coverage ${cov:-?} edges, ${seconds}s: no crash"
  else
    local crash
    crash="$(grep -o 'Test unit written to [^ ]*' "$log" | tail -1 | sed 's/Test unit written to //' || true)"
    echo "fuzz: $target: ${runs:-?} runs, coverage ${cov:-?} edges: CRASH (exit $rc), input ${crash:-unknown}," \
      "log $log" >&2
    failed=1
  fi
}

failed=0
run workcell_fuzz_tree tree tree.xml 16384
run workcell_fuzz_job job job.yaml 8192
exit "$failed"
