#!/usr/bin/env bash
# The whole test suite: install what is missing, build, run every test with CTest.
#   scripts/test.sh             Release build in build/
#   scripts/test.sh --sanitize  AddressSanitizer + UndefinedBehaviorSanitizer build in build-sanitize/
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if [ "${1:-}" = "--sanitize" ]; then
  export FELIS_BUILD_DIR=build-sanitize FELIS_BUILD_TYPE=RelWithDebInfo
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  bash scripts/build.sh -DFELIS_SANITIZE=ON -DFELIS_BUILD_BENCH=OFF -DFELIS_BUILD_PYTHON=OFF
  ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)"
else
  bash scripts/build.sh -DFELIS_REQUIRE_PYTHON=ON
  ctest --test-dir build --output-on-failure -j "$(nproc)"
fi
