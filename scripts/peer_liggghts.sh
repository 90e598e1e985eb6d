# Sourced by the side-by-side scripts (run_peer_plow.sh, run_peer_paddle.sh): checks that
# LIGGGHTS and MPI are installed and runs LIGGGHTS in the current folder.
#   require_liggghts SCRIPT_NAME
#   run_liggghts RANKS LOG args...   (screen output in LOG.screen; a failure names that file)

require_liggghts() {
  local tool
  for tool in liggghts mpirun; do
    command -v "$tool" > /dev/null || { echo "$1: $tool missing: bash scripts/setup.sh --peer" >&2; exit 1; }
  done
}

run_liggghts() {
  local np=$1 log=$2
  shift 2
  local mpi=(mpirun --oversubscribe -np "$np")
  if [ "$(id -u)" = 0 ]; then mpi=(mpirun --allow-run-as-root --oversubscribe -np "$np"); fi
  # LIGGGHTS 3.8 segfaults reading an STL mesh with "-screen none": keep the screen, in a file.
  "${mpi[@]}" liggghts "$@" -log "$log" -nocite > "$log.screen" 2>&1 ||
    { echo "LIGGGHTS failed, see $PWD/$log.screen" >&2; exit 1; }
}
