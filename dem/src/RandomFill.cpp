#include "dem/RandomFill.h"

#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>

namespace plowshare::dem {
namespace {

// Sparse grid of placed spheres for the overlap test.
class PlacementGrid {
 public:
  PlacementGrid(double cell_m, Vec3 origin) : cell_(cell_m), origin_(origin) {}
  void insert(const Vec3& x, double r) {
    cells_[key(cell_of(x))].push_back({x, r});
  }
  bool free(const Vec3& x, double r, double gap) const {
    const auto c = cell_of(x);
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (const auto& s : it->second) {
            const double cut = r + s.r + gap;
            if (norm2(s.x - x) < cut * cut) return false;
          }
        }
    return true;
  }

 private:
  struct Placed {
    Vec3 x;
    double r;
  };
  std::array<long, 3> cell_of(const Vec3& x) const {
    return {long(std::floor((x.x - origin_.x) / cell_)), long(std::floor((x.y - origin_.y) / cell_)),
            long(std::floor((x.z - origin_.z) / cell_))};
  }
  static long long key(const std::array<long, 3>& c) {
    return (long long)(c[0] & 0x1FFFFF) | ((long long)(c[1] & 0x1FFFFF) << 21) |
           ((long long)(c[2] & 0x1FFFFF) << 42);
  }
  double cell_;
  Vec3 origin_;
  std::unordered_map<long long, std::vector<Placed>> cells_;
};

}  // namespace

ErrorText RandomFillSettings::validate() const {
  if (auto e = region.validate()) return e;
  if (!(min_radius_m > 0.0 && max_radius_m >= min_radius_m))
    return "radius range must satisfy 0 < min <= max";
  if (target_count == 0 && !(target_mass_kg > 0.0)) return "set a target count or mass";
  if (target_mass_kg > 0.0 && !(density_kg_m3 > 0.0)) return "a target mass needs the density";
  if (!(min_gap_m >= 0.0)) return "min_gap must be >= 0";
  return std::nullopt;
}

Result<std::vector<ParticleSpec>> random_fill(const RandomFillSettings& s,
                                              std::span<const ParticleSpec> existing) {
  using R = Result<std::vector<ParticleSpec>>;
  if (auto e = s.validate()) return R::failure(*e);
  Vec3 lo, hi;
  s.region.bounds(lo, hi);
  double r_big = s.max_radius_m;
  for (const auto& p : existing) r_big = std::max(r_big, p.radius_m);
  PlacementGrid grid(2.0 * r_big + s.min_gap_m, lo);
  for (const auto& p : existing) grid.insert(p.position_m, p.radius_m);
  UniformRandom rng(s.seed);
  std::vector<ParticleSpec> out;
  double mass = 0.0;
  auto done = [&] {
    return s.target_count > 0 ? out.size() >= s.target_count : mass >= s.target_mass_kg;
  };
  // Random sequential addition saturates: give up after this many failures in a row.
  const std::size_t max_misses = s.max_attempts > 0 ? s.max_attempts : 100000;
  std::size_t misses = 0;
  while (!done()) {
    if (misses > max_misses)
      return R::failure("random fill placed only " + std::to_string(out.size()) +
                        " particles: the region is too small for the requested amount");
    ++misses;
    const double r = s.min_radius_m + (s.max_radius_m - s.min_radius_m) * rng.next();
    const Vec3 x{lo.x + (hi.x - lo.x) * rng.next(), lo.y + (hi.y - lo.y) * rng.next(),
                 lo.z + (hi.z - lo.z) * rng.next()};
    if (!s.region.contains(x, r)) continue;
    if (!grid.free(x, r, s.min_gap_m)) continue;
    grid.insert(x, r);
    misses = 0;
    ParticleSpec p;
    p.position_m = x;
    p.radius_m = r;
    p.material = s.material;
    p.family = s.family;
    p.velocity_m_s = s.velocity_m_s;
    out.push_back(p);
    mass += 4.0 / 3.0 * std::numbers::pi * r * r * r * s.density_kg_m3;
  }
  return out;
}

}  // namespace plowshare::dem
