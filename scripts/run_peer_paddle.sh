#!/usr/bin/env bash
# The rotating-paddle benchmark in both engines, back to back, on the same settled bed:
# bench/dem_paddle_bench settles N spheres, times our engine (with and without the paddle) and
# writes the bed, blade and numbers; LIGGGHTS then runs bench/peer/paddle.in from that bed.
#   bash scripts/setup.sh --peer && bash scripts/build.sh
#   bash scripts/run_peer_paddle.sh [N=20000] [timed_steps=1000] [WORK_DIR]
# Prints one line per engine and thread/rank count: particle-steps per second. One-rank and
# one-thread runs of both engines on one core (PEER_CORE, see peer_liggghts.sh).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
n="${1:-20000}"
steps="${2:-1000}"
work="${3:-$root/out/peer_paddle_$n}"
source "$root/scripts/peer_liggghts.sh"
require_liggghts run_peer_paddle.sh
mkdir -p "$work"
OMP_PLACES="$(our_places)" OMP_PROC_BIND=close \
  "$root/build/release/bench/dem_paddle_bench" "$n" spheres "$steps" 1,2 0.3 "$work"
cp "$root/bench/peer/paddle.in" "$work/paddle.in"
cd "$work"
for np in 1 2; do
  run_liggghts "$np" "log.paddle.np$np" -in paddle.in
  grep -q "Loop time" "log.paddle.np$np" ||
    { echo "run_peer_paddle.sh: no timed loop in $PWD/log.paddle.np$np" >&2; exit 1; }
  # The last "Loop time" is the timed run (the first is the 200-step warm-up).
  grep "Loop time" "log.paddle.np$np" | tail -n 1 | awk -v np="$np" '{
    secs = $4; steps = $9; atoms = $12;
    printf "liggghts ranks %d steps %d atoms %d seconds %.3f sphere_steps_per_s %.4g\n", np, steps, atoms, secs, atoms * steps / secs }'
done
