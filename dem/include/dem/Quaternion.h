#pragma once
// Unit quaternion for the orientation of rigid bodies (clumps): body frame to world frame.
#include <cmath>

#include "dem/Vec3.h"

namespace plowshare::dem {

struct Quaternion {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;

  static Quaternion about(const Vec3& unit_axis, double angle_rad) {
    const double s = std::sin(0.5 * angle_rad);
    return {std::cos(0.5 * angle_rad), unit_axis.x * s, unit_axis.y * s, unit_axis.z * s};
  }
  Quaternion operator*(const Quaternion& o) const {
    return {w * o.w - x * o.x - y * o.y - z * o.z, w * o.x + x * o.w + y * o.z - z * o.y,
            w * o.y - x * o.z + y * o.w + z * o.x, w * o.z + x * o.y - y * o.x + z * o.w};
  }
  Quaternion conjugate() const { return {w, -x, -y, -z}; }
  Quaternion normalized() const {
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    return {w / n, x / n, y / n, z / n};
  }
  // Body vector to world.
  Vec3 rotate(const Vec3& v) const {
    const Vec3 u{x, y, z};
    const Vec3 t = 2.0 * cross(u, v);
    return v + w * t + cross(u, t);
  }
  // World vector to body.
  Vec3 rotate_inverse(const Vec3& v) const { return conjugate().rotate(v); }
};

}  // namespace plowshare::dem
