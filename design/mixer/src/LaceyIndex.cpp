#include "design/mixer/LaceyIndex.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace plowshare::design::mixer {

using dem::Vec3;

dem::Region mixing_chamber(const Vec3& axis_start_m, const Vec3& axis_direction, double radius_m, double length_m) {
  dem::Region r;
  r.shape = dem::Region::Shape::cylinder;
  r.axis_start_m = axis_start_m;
  r.axis_direction = axis_direction;
  r.radius_m = radius_m;
  r.length_m = length_m;
  return r;
}

LaceyResult lacey_index(const std::vector<MixingGrain>& grains, const dem::Region& chamber, double voxel_size_m) {
  if (auto e = chamber.validate()) throw std::invalid_argument("Lacey index: the chamber: " + *e);
  if (!(voxel_size_m > 0.0) || !std::isfinite(voxel_size_m))
    throw std::invalid_argument("Lacey index: the voxel size must be > 0 m (got " + std::to_string(voxel_size_m) + ")");
  LaceyResult r;
  Vec3 hi;
  chamber.bounds(r.voxel_origin_m, hi);
  double volume_a = 0.0, volume_b = 0.0;
  struct Voxel {
    double a = 0.0, b = 0.0;
  };
  std::unordered_map<std::uint64_t, Voxel> voxels;
  for (std::size_t k = 0; k < grains.size(); ++k) {
    const MixingGrain& g = grains[k];
    const Vec3& x = g.centre_m;
    if (!(g.volume_m3 > 0.0) || !std::isfinite(g.volume_m3) || !std::isfinite(x.x + x.y + x.z))
      throw std::invalid_argument("Lacey index: grain " + std::to_string(k) + " has a non-positive volume or a non-finite position");
    (g.reference ? volume_a : volume_b) += g.volume_m3;
    if (!chamber.contains(x)) continue;
    ++r.chamber_grains;
    // Inside the chamber, so inside its box: the indices are small and non-negative.
    const auto cell = [&](double c, double o) { return std::uint64_t(std::floor((c - o) / voxel_size_m)); };
    const std::uint64_t key = cell(x.x, r.voxel_origin_m.x) | cell(x.y, r.voxel_origin_m.y) << 21 |
                              cell(x.z, r.voxel_origin_m.z) << 42;
    Voxel& v = voxels[key];
    (g.reference ? v.a : v.b) += g.volume_m3;
  }
  r.phi_m = volume_a / (volume_a + volume_b);
  r.segregated_variance = r.phi_m * (1.0 - r.phi_m);
  if (!(r.segregated_variance > 0.0))
    throw std::invalid_argument("Lacey index: the batch holds only one component (phi_m = " + std::to_string(r.phi_m) + ")");
  r.occupied_voxels = voxels.size();
  if (r.chamber_grains < 2) return r;  // S_r^2 = S_0^2: no index yet
  double weighted = 0.0, total = 0.0;
  for (const auto& [key, v] : voxels) {
    const double vi = v.a + v.b;
    const double phi = v.a / vi;
    weighted += vi * (phi - r.phi_m) * (phi - r.phi_m);
    total += vi;
  }
  r.variance = weighted / total;
  r.random_variance = r.segregated_variance / double(r.chamber_grains);
  r.relative_standard_deviation = std::sqrt(r.variance) / r.phi_m;
  r.index = (r.segregated_variance - r.variance) / (r.segregated_variance - r.random_variance);
  return r;
}

LaceyResult shuffled_lacey_floor(std::vector<MixingGrain> grains, const dem::Region& chamber, double voxel_size_m,
                                 std::uint64_t seed) {
  // Among the grains in the chamber, each position takes another grain's volume and label, so
  // that the chamber's composition and phi_m stay as they are.
  std::vector<std::size_t> inside;
  for (std::size_t k = 0; k < grains.size(); ++k)
    if (chamber.contains(grains[k].centre_m)) inside.push_back(k);
  std::mt19937_64 rng(seed);
  for (std::size_t k = inside.size(); k > 1; --k) {
    const std::size_t j = std::uniform_int_distribution<std::size_t>(0, k - 1)(rng);
    MixingGrain& a = grains[inside[k - 1]];
    MixingGrain& b = grains[inside[j]];
    std::swap(a.volume_m3, b.volume_m3);
    std::swap(a.reference, b.reference);
  }
  return lacey_index(grains, chamber, voxel_size_m);
}

}  // namespace plowshare::design::mixer
