#pragma once

#include "dem/Result.h"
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

// Rotation matrix as three rows (Rodrigues formula).
struct Rotation {
  Vec3 row0{1, 0, 0};
  Vec3 row1{0, 1, 0};
  Vec3 row2{0, 0, 1};

  static Rotation about(const Vec3& unit_axis, double angle_rad);
  Vec3 apply(const Vec3& v) const { return {dot(row0, v), dot(row1, v), dot(row2, v)}; }
  Vec3 apply_inverse(const Vec3& v) const {
    return row0 * v.x + row1 * v.y + row2 * v.z;
  }
};

}  // namespace plowshare::dem
