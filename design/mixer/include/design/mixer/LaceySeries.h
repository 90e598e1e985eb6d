#pragma once
// The Lacey index over a run: every snapshot of a dem run file (and its final state) as
// grains, the index at each voxel size asked for, its RSD and its shuffled floor, written into
// the run file as /metrics/lacey/<size>mm/{time_s, index, relative_standard_deviation,
// shuffled_floor, chamber_grains} with the group attributes voxel_size_m and voxel_origin_m.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "design/mixer/LaceyIndex.h"
#include "dem/Result.h"

namespace plowshare::design::mixer {

struct LaceySample {
  double time_s = 0.0;
  LaceyResult result;
  std::optional<double> shuffled_floor;
};

struct LaceySeries {
  double voxel_size_m = 0.05;
  std::vector<LaceySample> samples;
};

// One series per voxel size. A snapshot with fewer than two grains in the chamber has no index
// and no row in the file (nothing is written as NaN). Fails, naming the file, when the run file
// cannot be read or written, or when a group of that voxel size is there already.
dem::Result<std::vector<LaceySeries>> append_lacey_series(const std::string& h5_path, const dem::Region& chamber,
                                                          const std::vector<unsigned>& reference_materials,
                                                          const std::vector<double>& voxel_sizes_m,
                                                          std::uint64_t shuffle_seed = 1);

// The first time from which the index stays at or above `level` to the end; none if it
// never does.
std::optional<double> time_to_reach(const LaceySeries& series, double level);

}  // namespace plowshare::design::mixer
