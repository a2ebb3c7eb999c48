#!/usr/bin/env bash
# All of workcell's tests on a fresh Debian 12 machine, each part timed:
#   1. setup.sh (installs the Debian packages that are missing, builds ./build) and the test suite,
#      the malformed-input corpus among them;
#   2. the MuJoCo-free tests again under AddressSanitizer and UndefinedBehaviorSanitizer (./build-asan);
#   3. the libFuzzer targets of the tree and job loaders, FUZZ_SECONDS each (./build-fuzz);
#   4. an install into a temporary prefix and a program built against it with find_package(workcell).
# Set WORKCELL_QUICK=1 to run part 1 only. Exits non-zero when any part fails.
set -euo pipefail
cd "$(dirname "$0")/.."

part() {
  local name=$1
  shift
  local start=$SECONDS
  echo "== $name"
  if "$@"; then
    echo "== $name: passed in $((SECONDS - start)) s"
  else
    echo "== $name: FAILED after $((SECONDS - start)) s" >&2
    exit 1
  fi
}

# the browser test of workcell serve drives Debian's headless Chromium
# shellcheck source=scripts/packages.sh
source scripts/packages.sh
installMissing test chromium python3
# --timeout: a test that hangs fails after 15 minutes (the slowest take seconds) instead of holding CI
part "build and test suite" bash -c 'SETUP_TARGETS=all bash scripts/setup.sh && ctest --test-dir build --output-on-failure -j2 --timeout 900'
# MuJoCo's messages go to the episode: no test may leave its log file behind
logs=$(find . -name MUJOCO_LOG.TXT -not -path "./.git/*" | head -5)
if [ -n "$logs" ]; then
  echo "== MuJoCo wrote its log file, which workcell must never let happen: $logs" >&2
  exit 1
fi
[ "${WORKCELL_QUICK:-0}" = 1 ] && exit 0
part "sanitizers (ASan + UBSan)" bash scripts/sanitize.sh
part "fuzzers" env FUZZ_SECONDS="${FUZZ_SECONDS:-60}" bash scripts/fuzz.sh
part "install and find_package" bash scripts/consumer.sh
