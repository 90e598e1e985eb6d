#pragma once
// The Lacey mixing index exactly as the paper defines it (Bianchi et al. 2026, eqs. 5-10):
//   phi_m = V_A / (V_A + V_B) over every grain of the batch, those still in the hopper included;
//   cubic voxels of side `voxel_size_m` on a grid whose origin is the minimum corner of the
//   chamber's axis-aligned box; only grains whose centre is inside the chamber count in them;
//   phi_i = V_A,i / (V_A,i + V_B,i) in each occupied voxel;
//   S^2 = sum_i V_i (phi_i - phi_m)^2 / sum_i V_i, with V_i = V_A,i + V_B,i;
//   S_0^2 = phi_m (1 - phi_m); S_r^2 = S_0^2 / N, N the grains in the chamber;
//   M = (S_0^2 - S^2) / (S_0^2 - S_r^2): 0 segregated, 1 an ideal random mixture.
// A grain (a free sphere or a whole clump) counts with its solid volume at its centre of mass.
#include <cstdint>
#include <optional>
#include <vector>

#include "dem/Region.h"
#include "dem/Vec3.h"

namespace plowshare::design::mixer {

// The mixing chamber: the drum's cylinder. Grains outside it (in the hopper, in its neck)
// belong to the batch but not to the chamber.
dem::Region mixing_chamber(const dem::Vec3& axis_start_m, const dem::Vec3& axis_direction, double radius_m,
                           double length_m);

struct MixingGrain {
  dem::Vec3 centre_m;
  double volume_m3 = 0.0;
  bool reference = false;  // of the reference component A (the paper's: corn starch)
};

struct LaceyResult {
  std::optional<double> index;  // none while fewer than two grains are in the chamber
  double phi_m = 0.0;           // eq. 5
  double variance = 0.0;        // S^2, eq. 7
  double segregated_variance = 0.0;  // S_0^2, eq. 8
  double random_variance = 0.0;      // S_r^2, eq. 9
  // sqrt(S^2) / phi_m: the weighted relative standard deviation of the voxels' fractions.
  double relative_standard_deviation = 0.0;
  std::size_t chamber_grains = 0;  // N
  std::size_t occupied_voxels = 0;
  dem::Vec3 voxel_origin_m;
};

// Throws std::invalid_argument for a voxel size that is not positive, a grain of non-positive
// or non-finite volume or position, or a batch without both components (S_0^2 = 0).
LaceyResult lacey_index(const std::vector<MixingGrain>& grains, const dem::Region& chamber, double voxel_size_m);

// The index of the same positions with the chamber's grains shuffled among them (each position
// takes another grain's volume and component, a Fisher-Yates shuffle seeded by `seed`; the
// chamber's composition and phi_m are kept): what chance alone gives at this voxel size and
// number of grains, the level a measured index is to be read against.
LaceyResult shuffled_lacey_floor(std::vector<MixingGrain> grains, const dem::Region& chamber, double voxel_size_m,
                                 std::uint64_t seed);

}  // namespace plowshare::design::mixer
