#include "dem/TimeStepEstimate.h"

#include <cmath>
#include <numbers>

namespace plowshare::dem {

double rayleigh_time_s(const Material& m, double radius_m) {
  const double shear = m.youngs_modulus_pa / (2.0 * (1.0 + m.poisson_ratio));
  return std::numbers::pi * radius_m * std::sqrt(m.density_kg_m3 / shear) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

namespace {

// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5}; t = 2.9432 delta_max / v.
double hertz_time(double e_star, double r_star, double m_star, double v) {
  const double delta_max = std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  return 2.9432 * delta_max / v;
}

double sphere_mass(const Material& m, double radius_m) {
  return 4.0 / 3.0 * std::numbers::pi * std::pow(radius_m, 3) * m.density_kg_m3;
}

}  // namespace

double hertz_contact_time_s(const Material& m, double radius_m, double impact_speed_m_s) {
  // E / (2 (1 - nu^2)): effective_youngs_modulus_pa(m, m) up to the last bit, kept in this
  // form so that time steps (and runs) stay bitwise what they were.
  const double e_star = m.youngs_modulus_pa / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
  return hertz_time(e_star, 0.5 * radius_m, 0.5 * sphere_mass(m, radius_m), impact_speed_m_s);
}

double hertz_wall_contact_time_s(const Material& particle, const Material& wall, double radius_m,
                                 double impact_speed_m_s) {
  return hertz_time(effective_youngs_modulus_pa(particle, wall), radius_m, sphere_mass(particle, radius_m), impact_speed_m_s);
}

}  // namespace plowshare::dem
