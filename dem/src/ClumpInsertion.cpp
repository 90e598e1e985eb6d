#include "dem/ClumpInsertion.h"

#include <cmath>
#include <numbers>

#include "dem/HcpLatticeSampler.h"

namespace plowshare::dem {

Quaternion random_orientation(UniformRandom& rng) {
  double g[4];
  for (int k = 0; k < 4; k += 2) {
    // Box-Muller; 1 - u keeps the logarithm finite.
    const double u = 1.0 - rng.next(), v = rng.next();
    const double r = std::sqrt(-2.0 * std::log(u));
    g[k] = r * std::cos(2.0 * std::numbers::pi * v);
    g[k + 1] = r * std::sin(2.0 * std::numbers::pi * v);
  }
  const Quaternion q{g[0], g[1], g[2], g[3]};
  const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  return n2 > 1e-20 ? q.normalized() : Quaternion{};
}

std::vector<ClumpSpec> clumps_at(std::span<const Vec3> centres, const ClumpSpec& prototype,
                                 std::uint64_t seed) {
  UniformRandom rng(seed);
  std::vector<ClumpSpec> out;
  out.reserve(centres.size());
  for (const Vec3& x : centres) {
    ClumpSpec c = prototype;
    c.position_m = x;
    c.orientation = random_orientation(rng);
    out.push_back(c);
  }
  return out;
}

std::vector<ClumpSpec> clump_lattice(const Region& region, const ClumpTemplate& t,
                                     const ClumpSpec& prototype, double spacing_m,
                                     std::uint64_t seed) {
  const double r = t.bounding_radius_m;
  const auto centres = hcp_lattice(region, spacing_m > 0.0 ? spacing_m : 2.0 * r, r);
  return clumps_at(centres, prototype, seed);
}

Result<std::vector<ClumpSpec>> random_clump_fill(const RandomFillSettings& settings,
                                                 const ClumpTemplate& t, const ClumpSpec& prototype,
                                                 std::span<const ParticleSpec> existing) {
  using R = Result<std::vector<ClumpSpec>>;
  RandomFillSettings f = settings;
  f.min_radius_m = f.max_radius_m = t.bounding_radius_m;
  if (f.target_mass_kg > 0.0) {
    if (!(f.density_kg_m3 > 0.0)) return R::failure("a target mass needs the density");
    // As for spheres, stop at the first clump that reaches the mass.
    f.target_count = std::size_t(std::ceil(f.target_mass_kg / t.mass_kg(f.density_kg_m3)));
    f.target_mass_kg = 0.0;
  }
  auto placed = random_fill(f, existing);
  if (!placed) return R::failure(placed.error());
  std::vector<Vec3> centres;
  for (const auto& p : placed.value()) centres.push_back(p.position_m);
  // The orientations come from their own stream, so they do not disturb the positions.
  auto out = clumps_at(centres, prototype, settings.seed * 0x2545F4914F6CDD1Dull + 17);
  for (auto& c : out) c.velocity_m_s = settings.velocity_m_s;
  return out;
}

std::vector<ParticleSpec> bounding_spheres(std::span<const ClumpSpec> clumps,
                                           std::span<const ClumpTemplate> templates) {
  std::vector<ParticleSpec> out;
  for (const auto& c : clumps) {
    ParticleSpec p;
    p.position_m = c.position_m;
    p.radius_m = c.template_index < templates.size() ? templates[c.template_index].bounding_radius_m : 0.0;
    out.push_back(p);
  }
  return out;
}

}  // namespace plowshare::dem
