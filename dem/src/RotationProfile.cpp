#include "dem/RotationProfile.h"

#include <cmath>

namespace plowshare::dem {

double RotationProfile::omega_rad_s(double t_s) const {
  const double t = t_s - start_time_s;
  if (t <= 0.0) return 0.0;
  if (t < ramp_time_s) return final_omega_rad_s * t / ramp_time_s;
  return final_omega_rad_s;
}

double RotationProfile::angle_rad(double t_s) const {
  const double t = t_s - start_time_s;
  if (t <= 0.0) return 0.0;
  if (t < ramp_time_s) return 0.5 * final_omega_rad_s * t * t / ramp_time_s;
  return final_omega_rad_s * (t - 0.5 * ramp_time_s);
}

ErrorText RotationProfile::validate() const {
  if (!(norm(axis) > 0.0)) return "rotation axis must be non-zero";
  if (!(ramp_time_s >= 0.0)) return "rotation ramp time must be >= 0";
  if (!std::isfinite(final_omega_rad_s)) return "rotation angular velocity must be finite";
  return std::nullopt;
}

}  // namespace plowshare::dem
