#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dem/ParticleStore.h"
#include "dem/Region.h"
#include "dem/Result.h"

namespace plowshare::dem {

struct RandomFillSettings {
  Region region;
  double min_radius_m = 0.0;
  double max_radius_m = 0.0;  // radius uniform in [min, max]
  unsigned material = 0;
  unsigned family = 0;
  double density_kg_m3 = 0.0;   // for target_mass_kg
  std::size_t target_count = 0;  // stop at this many, or
  double target_mass_kg = 0.0;   // at this mass, whichever is set
  double min_gap_m = 0.0;        // extra clearance between spheres
  Vec3 velocity_m_s;
  std::uint64_t seed = 1;
  std::size_t max_attempts = 0;  // failed tries in a row before giving up; 0: 100000

  ErrorText validate() const;
};

// Random sequential addition without overlaps (with each other and with `existing`).
// Fails with a clear message when the region cannot take the requested amount.
Result<std::vector<ParticleSpec>> random_fill(const RandomFillSettings& settings,
                                              std::span<const ParticleSpec> existing = {});

// Deterministic, library-independent uniform numbers in [0, 1).
class UniformRandom {
 public:
  explicit UniformRandom(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 1) {}
  double next() {
    // splitmix64
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

}  // namespace plowshare::dem
