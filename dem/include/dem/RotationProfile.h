#pragma once

#include "dem/Result.h"
#include "dem/Rotation.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

// Prescribed rigid rotation about a fixed axis: angular velocity ramps linearly from zero to
// final_omega_rad_s over ramp_time_s, then stays constant (the paper's shaft and chopper).
struct RotationProfile {
  Vec3 origin_m;
  Vec3 axis{0.0, 0.0, 1.0};  // normalised when the simulation is created
  double ramp_time_s = 0.0;
  double final_omega_rad_s = 0.0;
  double start_time_s = 0.0;

  double omega_rad_s(double t_s) const;
  double angle_rad(double t_s) const;
  ErrorText validate() const;
};

}  // namespace plowshare::dem
