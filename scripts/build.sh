#!/usr/bin/env bash
# Configures and builds plowshare in Release (build/release). Needs the packages of setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache hits across checkouts in different folders (CI clones main elsewhere).
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
jobs="${JOBS:-$(nproc)}"
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j "$jobs"
