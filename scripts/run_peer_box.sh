#!/usr/bin/env bash
# The settled-box benchmark in both engines on one bed, in rounds back to back:
# bench/dem_box_bench settles N spheres once (checkpoint BED in the work folder) and writes the
# bed as a LAMMPS data file; LIGGGHTS' deck (shared/peers/liggghts/bench_box.in) turns it into
# its restart (mode settle, tsettle 0), then each round times LIGGGHTS at the given Verlet skins
# on 1 and 2 ranks and ours (cdt rolling as the deck) at its skins on 1 and 2 threads, one-rank
# and one-thread runs on the same core (PEER_CORE, see peer_liggghts.sh).
#   bash scripts/setup.sh --peer && bash scripts/build.sh
#   bash scripts/run_peer_box.sh [N=20000] [timed_steps=1000] [rounds=3] [skins_m="0.0005 0.002"] [WORK_DIR] [our_skins_m="0.0005 0.001"] [law_precisions="double"]
# law_precisions lists our batch law's precisions to time (double, mixed, float: ContactModelSettings.h).
# Prints one line per round, engine, skin and thread/rank count: particle-steps per second
# (LIGGGHTS' contact histories start empty on that bed and build up in its 200 warm-up steps).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
peer="${PEER_DIR:-$root/../shared/peers/liggghts}"
n="${1:-20000}"
steps="${2:-1000}"
rounds="${3:-3}"
skins="${4:-0.0005 0.002}"
work="${5:-$root/out/peer_box_$n}"
our_skins="${6:-0.0005 0.001}"
precisions="${7:-double}"
source "$root/scripts/peer_liggghts.sh"
require_liggghts run_peer_box.sh
bench="$root/build/release/bench/dem_box_bench"
[ -x "$bench" ] || { echo "run_peer_box.sh: $bench missing: bash scripts/build.sh" >&2; exit 1; }
mkdir -p "$work"
work="$(cd "$work" && pwd)"
peer="$(cd "$peer" && pwd)"
cd "$work"
cp "$peer/bench_box.in" bench_box.in
"$bench" "$n" 10 2 0.4 0.001 "bed_$n.ckpt" - cdt "bed_$n.data" | grep "^#"
run_liggghts 2 log.convert -in bench_box.in -var mode settle -var N "$n" -var init "bed_$n.data" -var tsettle 0
for r in $(seq "$rounds"); do
  for skin in $skins; do
    for np in 1 2; do
      run_liggghts "$np" "log.box.np$np.skin$skin" -in bench_box.in -var mode measure -var N "$n" \
        -var nsteps "$steps" -var skin "$skin"
      grep "Loop time" "log.box.np$np.skin$skin" | tail -n 1 | awk -v r="$r" -v np="$np" -v skin="$skin" '{
        secs = $4; steps = $9; atoms = $12;
        printf "round %d liggghts skin_m %s ranks %d particle_steps_per_s %.4g\n", r, skin, np, atoms * steps / secs }'
    done
  done
  for precision in $precisions; do
    for skin in $our_skins; do
      OMP_PLACES="$(our_places)" OMP_PROC_BIND=close "$bench" "$n" "$steps" 1,2 0.4 "$skin" "bed_$n.ckpt" - cdt - "$precision" |
        grep -v "^#" | tail -n 2 | awk -v r="$r" -v skin="$skin" -v precision="$precision" '{
          printf "round %d plowshare %s skin_m %s threads %d particle_steps_per_s %s contacts_per_particle %s bytes_per_particle %s\n", r, precision, skin, $2, $5, $6, $7 }'
    done
  done
done
