#!/usr/bin/env bash
# Builds stride with warnings as errors and runs every test under ctest.
#   tools/test.sh            release build in build/, all tests
# Extra arguments go to ctest (e.g. tools/test.sh -R Walk).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${STRIDE_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTRIDE_WERROR=ON >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" "$@"
