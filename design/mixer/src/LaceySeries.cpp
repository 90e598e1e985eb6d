#include "design/mixer/LaceySeries.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "design/mixer/RunFileGrains.h"
#include "dem/Hdf5Tables.h"

namespace plowshare::design::mixer {

dem::Result<std::vector<LaceySeries>> append_lacey_series(const std::string& h5_path, const dem::Region& chamber,
                                                          const std::vector<unsigned>& reference_materials,
                                                          const std::vector<double>& voxel_sizes_m,
                                                          std::uint64_t shuffle_seed) {
  using R = dem::Result<std::vector<LaceySeries>>;
  auto snapshots = read_grain_snapshots(h5_path, reference_materials);
  if (!snapshots) return R::failure(snapshots.error());
  // The voxel grid's origin is the chamber box's minimum corner, whatever the voxel size.
  dem::Vec3 origin, far_corner;
  chamber.bounds(origin, far_corner);
  std::vector<LaceySeries> all;
  for (double size : voxel_sizes_m) {
    LaceySeries series;
    series.voxel_size_m = size;
    std::vector<dem::Hdf5Dataset> columns(5);
    const char* names[] = {"time_s", "index", "relative_standard_deviation", "shuffled_floor", "chamber_grains"};
    const char* units[] = {"s", "1", "1", "1", "1"};
    for (int k = 0; k < 5; ++k) columns[k].name = names[k], columns[k].unit = units[k];
    for (const auto& snap : snapshots.value()) {
      LaceySample sample;
      sample.time_s = snap.time_s;
      try {
        sample.result = lacey_index(snap.grains, chamber, size);
        if (sample.result.index)
          sample.shuffled_floor = shuffled_lacey_floor(snap.grains, chamber, size, shuffle_seed).index;
      } catch (const std::invalid_argument& e) {
        return R::failure(h5_path + ": snapshot at t = " + std::to_string(snap.time_s) + " s: " + e.what());
      }
      if (sample.result.index) {
        const double row[] = {sample.time_s, *sample.result.index, sample.result.relative_standard_deviation,
                              sample.shuffled_floor.value_or(*sample.result.index),
                              double(sample.result.chamber_grains)};
        for (int k = 0; k < 5; ++k) columns[k].real.push_back(row[k]);
      }
      series.samples.push_back(sample);
    }
    char group[64], size_text[32], origin_text[96];
    std::snprintf(group, sizeof group, "/metrics/lacey/%gmm", size * 1000.0);
    std::snprintf(size_text, sizeof size_text, "%.17g", size);
    std::snprintf(origin_text, sizeof origin_text, "%.17g %.17g %.17g", origin.x, origin.y, origin.z);
    if (auto e = dem::append_hdf5_group(
            h5_path, group, columns,
            {{"voxel_size_m", size_text},
             {"voxel_origin_m", origin_text},
             {"definition", "Lacey index of Bianchi et al. 2026, eqs. 5-10; rows: snapshots with at least two grains in "
                            "the chamber; docs/metrics.md"}}))
      return R::failure(*e);
    all.push_back(std::move(series));
  }
  return all;
}

std::optional<double> time_to_reach(const LaceySeries& series, double level) {
  std::optional<double> since;
  for (const auto& s : series.samples) {
    if (!s.result.index) continue;
    if (*s.result.index >= level) {
      if (!since) since = s.time_s;
    } else {
      since.reset();
    }
  }
  return since;
}

}  // namespace plowshare::design::mixer
