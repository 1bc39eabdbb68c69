#!/usr/bin/env bash
# Configures and builds felis into build/ (or $FELIS_BUILD_DIR). Extra arguments go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${FELIS_BUILD_DIR:-build}"
jobs="${FELIS_JOBS:-$(nproc)}"
mkdir -p "$build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="${FELIS_BUILD_TYPE:-Release}" "$@" >"$build_dir/configure.log" 2>&1 \
  || { cat "$build_dir/configure.log"; exit 1; }
cmake --build "$build_dir" -j "$jobs"
