#include "dem/TimeStepEstimate.h"

#include <cmath>
#include <numbers>

namespace plowshare::dem {

double rayleigh_time_s(const Material& m, double radius_m) {
  const double shear = m.youngs_modulus_pa / (2.0 * (1.0 + m.poisson_ratio));
  return std::numbers::pi * radius_m * std::sqrt(m.density_kg_m3 / shear) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

double hertz_contact_time_s(const Material& m, double radius_m, double impact_speed_m_s) {
  const double e_star = m.youngs_modulus_pa / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
  const double r_star = 0.5 * radius_m;
  const double mass = 4.0 / 3.0 * std::numbers::pi * std::pow(radius_m, 3) * m.density_kg_m3;
  const double m_star = 0.5 * mass;
  // delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5}; t = 2.9432 delta_max / v.
  const double delta_max = std::pow(
      15.0 * m_star * impact_speed_m_s * impact_speed_m_s / (16.0 * e_star * std::sqrt(r_star)),
      0.4);
  return 2.9432 * delta_max / impact_speed_m_s;
}

}  // namespace plowshare::dem
