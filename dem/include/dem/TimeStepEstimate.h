#pragma once

#include <string>

#include "dem/Material.h"

namespace plowshare::dem {

// Rayleigh wave time of a sphere: pi R sqrt(rho / G) / (0.1631 nu + 0.8766).
double rayleigh_time_s(const Material& m, double radius_m);
// Duration of an undamped Hertz impact of two equal spheres at relative speed v.
double hertz_contact_time_s(const Material& m, double radius_m, double impact_speed_m_s);
// Duration of an undamped Hertz impact of a sphere on a fixed wall of another material
// (R* = R, m* = m, E* from both materials).
double hertz_wall_contact_time_s(const Material& particle, const Material& wall, double radius_m,
                                 double impact_speed_m_s);

struct TimeStepAdvice {
  double rayleigh_time_s = 0.0;
  double hertz_time_s = 0.0;
  double recommended_s = 0.0;  // min(0.1 T_R, T_H / 50)
  double safe_limit_s = 0.0;   // min(0.2 T_R, T_H / 20): above it the user gets a warning
};

}  // namespace plowshare::dem
