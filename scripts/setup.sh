#!/usr/bin/env bash
# Installs every Debian package plowshare needs to build, test and benchmark.
# Idempotent; fails loudly on the first error. Run as root (or with sudo). Chromium is for
# the test that loads a study's report.html in a real browser.
#   bash scripts/setup.sh          build, test, benchmark
#   bash scripts/setup.sh --peer   also LIGGGHTS (the peer engine), Open MPI and the Python
#                                  packages that the side-by-side scripts and plots use
set -euo pipefail

if [ "$(id -u)" -ne 0 ]; then
  echo "setup.sh: must run as root (apt-get install)" >&2
  exit 1
fi

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libeigen3-dev
  libassimp-dev
  libnlopt-cxx-dev
  libhdf5-dev
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev
  libtomlplusplus-dev
  libcli11-dev
  nlohmann-json3-dev
  chromium
)

if [ "${1:-}" = "--peer" ]; then
  packages+=(liggghts openmpi-bin python3-h5py python3-numpy python3-matplotlib)
elif [ -n "${1:-}" ]; then
  echo "setup.sh: unknown option '$1' (expected --peer or nothing)" >&2
  exit 2
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${packages[@]}"
echo "setup.sh: all ${#packages[@]} packages present"
