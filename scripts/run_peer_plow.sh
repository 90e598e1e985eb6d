#!/usr/bin/env bash
# The LIGGGHTS peer plow case in our engine, side by side with the peer's recorded series.
#   bash scripts/run_peer_plow.sh [WORK_DIR]      (about 5 minutes on 2 cores)
# Takes the peer's particles and blade from ../shared/peers/liggghts (gen_init.py drum 50000,
# results/plow.stl), runs studies/dem/peer_plow/scenario.toml, and compares the drive torque
# with results/plow_ft_50000_cdt_np2.txt (needs Debian's python3-h5py and python3-matplotlib).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
peer="${PEER_DIR:-$root/../shared/peers/liggghts}"
work="${1:-$root/out/peer_plow}"
mkdir -p "$work"
python3 "$peer/gen_init.py" drum 50000 "$work/init_drum_50000.data"
cp "$peer/results/plow.stl" "$work/plow.stl"
cp "$root/studies/dem/peer_plow/scenario.toml" "$work/scenario.toml"
"$root/build/release/design-study" dem "$work/scenario.toml" --out "$work"
/usr/bin/python3 "$root/scripts/compare_peer_plow.py" "$work/scenario.h5" \
  "$peer/results/plow_ft_50000_cdt_np2.txt" "$work/peer_plow_torque.png" 0.3
