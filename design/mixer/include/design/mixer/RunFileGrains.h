#pragma once
// The grains of a dem run file's snapshots (docs/dem-output.md), as the Lacey index counts
// them: a free sphere at its centre with its volume, a clump at its centre of mass with its
// template's solid volume (/clump_templates/<k> volume_m3), never its member spheres.
#include <string>
#include <vector>

#include "design/mixer/LaceyIndex.h"
#include "dem/Result.h"

namespace plowshare::design::mixer {

struct GrainSnapshot {
  double time_s = 0.0;
  std::vector<MixingGrain> grains;
};

// Every snapshot in order; a grain is of the reference component when its material index is
// one of `reference_materials`. Fails, naming the file and the dataset, when a snapshot cannot
// be read.
dem::Result<std::vector<GrainSnapshot>> read_grain_snapshots(const std::string& h5_path,
                                                             const std::vector<unsigned>& reference_materials);

}  // namespace plowshare::design::mixer
