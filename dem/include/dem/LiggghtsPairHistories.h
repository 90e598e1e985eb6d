#pragma once
// Tangential contact histories written by LIGGGHTS, so that a run started from a LIGGGHTS bed
// (LammpsDataFile.h) also starts with the bed's sticking contacts, as a LIGGGHTS restart does.
#include <string>
#include <vector>

#include "dem/Result.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

// One particle pair's history: the shear displacement of atom a relative to atom b (LIGGGHTS'
// `tangential history`: it adds v_t dt of a relative to b, and its force on a is -k_t shear,
// the convention of this engine's ContactState::tangential_m from a to b).
struct LiggghtsPairHistory {
  long atom_a = 0;
  long atom_b = 0;
  Vec3 shear_m;
};

// Reads a LIGGGHTS `dump local` of `compute pair/gran/local id history` (columns: id1 id2
// periodic-flag shearx sheary shearz), the last snapshot in the file. Errors name the file and
// line.
Result<std::vector<LiggghtsPairHistory>> read_liggghts_pair_histories(const std::string& path);

}  // namespace plowshare::dem
