#pragma once
// Reads a LAMMPS/LIGGGHTS data file of atom_style granular ("id type diameter density x y z"
// with optional image flags, and an optional Velocities section "id vx vy vz wx wy wz"), so
// that this engine can start from exactly the particles of a peer deck
// (shared/peers/liggghts/gen_init.py, or a LIGGGHTS write_data of a settled bed).
#include <string>
#include <vector>

#include "dem/ParticleStore.h"
#include "dem/Result.h"

namespace plowshare::dem {

struct LammpsGranularData {
  std::vector<ParticleSpec> particles;  // ordered by atom id
  std::vector<int> atom_type;           // per particle, as in the file
  std::vector<double> density_kg_m3;    // per particle, as in the file
  std::vector<long> atom_id;            // per particle, ascending
  Vec3 box_lo_m, box_hi_m;
};

// Errors name the file and line. Particles get material = atom type - 1.
Result<LammpsGranularData> read_lammps_granular_data(const std::string& path);

}  // namespace plowshare::dem
