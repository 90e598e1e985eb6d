#include "dem/InflowSource.h"

#include <cmath>
#include <numbers>

#include "dem/ClumpInsertion.h"
#include "dem/RandomFill.h"

namespace plowshare::dem {

ErrorText InflowSettings::validate() const {
  if (auto e = region.validate()) return "inflow: " + *e;
  if (!(mass_rate_kg_s > 0.0)) return "inflow: mass rate must be > 0";
  if (clump_template < 0 && !(min_radius_m > 0.0 && max_radius_m >= min_radius_m))
    return "inflow: radius range must satisfy 0 < min <= max";
  if (check_every_steps == 0) return "inflow: check_every_steps must be > 0";
  return std::nullopt;
}

Result<InflowSource> InflowSource::create(const InflowSettings& settings) {
  if (auto e = settings.validate()) return Result<InflowSource>::failure(*e);
  InflowSource s;
  s.settings_ = settings;
  return s;
}

std::size_t InflowSource::apply(Simulation& sim) const {
  const InflowSettings& s = settings_;
  if (sim.step_count() % s.check_every_steps != 0) return 0;
  const double t = std::min(sim.time_s(), s.end_time_s);
  if (t <= s.start_time_s) return 0;
  const ParticleStore& p = sim.particles();
  double inserted_kg = 0.0;
  std::size_t inserted = 0;
  std::vector<ParticleSpec> nearby;
  Vec3 lo, hi;
  s.region.bounds(lo, hi);
  const bool clumps = s.clump_template >= 0;
  if (clumps && std::size_t(s.clump_template) >= sim.clump_templates().size()) return 0;
  const double insert_radius =
      clumps ? sim.clump_templates()[std::size_t(s.clump_template)].bounding_radius_m : s.max_radius_m;
  const double reach = 2.0 * insert_radius;
  if (clumps) {
    const BodyStore& b = sim.bodies();
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (b.family[k] != s.family) continue;
      inserted_kg += b.mass[k];
      ++inserted;
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!clumps && p.family[i] == s.family) {
      inserted_kg += p.mass[i];
      ++inserted;
    }
    const Vec3 x = p.position[i];
    if (x.x > lo.x - reach && x.x < hi.x + reach && x.y > lo.y - reach && x.y < hi.y + reach &&
        x.z > lo.z - reach && x.z < hi.z + reach) {
      ParticleSpec q;
      q.position_m = x;
      q.radius_m = p.radius[i];
      nearby.push_back(q);
    }
  }
  const double due_kg = s.mass_rate_kg_s * (t - s.start_time_s) - inserted_kg;
  if (due_kg <= 0.0) return 0;
  RandomFillSettings f;
  f.region = s.region;
  f.min_radius_m = s.min_radius_m;
  f.max_radius_m = s.max_radius_m;
  f.material = s.material;
  f.family = s.family;
  f.density_kg_m3 = sim.materials().material(s.material).density_kg_m3;
  f.target_mass_kg = due_kg;
  f.velocity_m_s = s.velocity_m_s;
  // The seed depends on how much was inserted so far, so a restart draws the same particles.
  f.seed = s.seed * 1000003ull + inserted;
  f.max_attempts = 20000;
  if (clumps) {
    ClumpSpec prototype;
    prototype.template_index = unsigned(s.clump_template);
    prototype.material = s.material;
    prototype.family = s.family;
    const ClumpTemplate& t = sim.clump_templates()[std::size_t(s.clump_template)];
    auto fill = random_clump_fill(f, t, prototype, nearby);
    if (!fill) {
      f.target_mass_kg = 0.0;
      f.target_count = 1;
      fill = random_clump_fill(f, t, prototype, nearby);
      if (!fill) return 0;
    }
    sim.add_clumps(fill.value());
    return fill.value().size();
  }
  auto fill = random_fill(f, nearby);
  if (!fill) {
    // Region full for now: insert what fits one particle at a time next time.
    f.target_mass_kg = 0.0;
    f.target_count = 1;
    fill = random_fill(f, nearby);
    if (!fill) return 0;
  }
  const std::size_t added = fill.value().size();
  sim.add_particles(fill.value());
  return added;
}

}  // namespace plowshare::dem
