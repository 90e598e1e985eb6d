#!/usr/bin/env bash
# Builds plowshare in Release and runs every test through ctest; then builds the test suites
# with address and undefined-behaviour sanitizers and runs the fast ones (tests whose name
# contains "Slow" are left to the Release run). PLOWSHARE_SKIP_SANITIZERS=1 skips the second part.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache hits across checkouts in different folders (CI clones main elsewhere).
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
# The sanitizer build has debug info, for which ccache also hashes the folder unless told not
# to; the cost is a debug-info folder that may name the checkout an object was first built in.
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
jobs="${JOBS:-$(nproc)}"

bash scripts/build.sh
ctest --test-dir build/release --output-on-failure -j "$jobs"

if [ "${PLOWSHARE_SKIP_SANITIZERS:-0}" != "1" ]; then
  cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DPLOWSHARE_SANITIZE=ON -DPLOWSHARE_BUILD_BENCH=OFF
  cmake --build build/sanitize -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build/sanitize --output-on-failure -j "$jobs" -E "Slow"
fi
