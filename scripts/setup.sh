#!/usr/bin/env bash
# Installs every Debian package plowshare needs to build, test and benchmark.
# Idempotent; fails loudly on the first error. Run as root (or with sudo).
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
)

export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${packages[@]}"
echo "setup.sh: all ${#packages[@]} packages present"
