#pragma once

#include <cstdint>

#include "dem/Region.h"
#include "dem/Result.h"
#include "dem/Simulation.h"

namespace plowshare::dem {

struct InflowSettings {
  Region region;               // particles appear inside it (a thin slab or disc is typical)
  double mass_rate_kg_s = 0.0;
  double min_radius_m = 0.0;
  double max_radius_m = 0.0;
  unsigned material = 0;
  unsigned family = 1;         // must be unique to this source: it counts what it inserted
  Vec3 velocity_m_s;
  double start_time_s = 0.0;
  double end_time_s = 1e300;
  std::uint64_t seed = 1;
  unsigned check_every_steps = 50;
  // >= 0: insert clumps of this template of the simulation (random orientations, placed as
  // their bounding spheres; the radii above are then ignored) instead of spheres.
  int clump_template = -1;

  ErrorText validate() const;
};

// Inserts particles at a mass rate. It keeps no state of its own: what it has inserted is read
// from the particles of its family, so a restarted run continues it exactly.
class InflowSource {
 public:
  static Result<InflowSource> create(const InflowSettings& settings);
  // Call after every step; acts every check_every_steps steps. Returns particles added.
  std::size_t apply(Simulation& sim) const;
  const InflowSettings& settings() const { return settings_; }

 private:
  InflowSettings settings_;
};

}  // namespace plowshare::dem
