#pragma once

#include <string>
#include <vector>

#include "dem/Result.h"
#include "dem/Simulation.h"

namespace plowshare::dem {

// Binary checkpoint of the complete dynamic state: every particle field (forces included, as
// velocity Verlet needs them for its first half kick), wall-contact history, pair history keyed
// by particle ids, and the step count. The static set-up (materials, models, walls, meshes, clump
// templates, time step, gravity) comes from the same scenario on restart; its digests
// (SetupDigest.h) are written with the state, and a set-up that differs is refused with the
// parts named.
//
// Writing re-sorts and rebuilds the neighbour list first (Simulation::rebuild_now) and reading
// rebuilds, so a restarted run continues bitwise identically to the run that wrote the file.
// The file is written beside its target and renamed, so a crash never leaves half a file.
//
// The per-triangle force sums of the mesh walls and the observers' states (opaque bytes, in
// observer order: RunController's) travel in the same file, so that what the observers measured
// and the engine's state always belong to the same step. A file from before they were added
// reads with the sums at zero and no observer states.
ErrorText write_checkpoint(Simulation& sim, const std::string& path,
                           const std::vector<std::string>& observer_states = {});
ErrorText read_checkpoint(const std::string& path, Simulation& sim,
                          std::vector<std::string>* observer_states = nullptr);

}  // namespace plowshare::dem
