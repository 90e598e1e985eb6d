#!/usr/bin/env bash
# Configures and builds plowshare in Release (build/release). Needs the packages of setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-$(nproc)}"
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j "$jobs"
