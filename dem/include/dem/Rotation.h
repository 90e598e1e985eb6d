#pragma once

#include "dem/Vec3.h"

namespace plowshare::dem {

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
