#pragma once

#include "dem/Quaternion.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

// Rotation matrix as three rows (Rodrigues formula).
struct Rotation {
  Vec3 row0{1, 0, 0};
  Vec3 row1{0, 1, 0};
  Vec3 row2{0, 0, 1};

  static Rotation about(const Vec3& unit_axis, double angle_rad);
  // The matrix of a unit quaternion (body or rest frame to world).
  static Rotation from(const Quaternion& q) {
    const Vec3 c0 = q.rotate({1, 0, 0}), c1 = q.rotate({0, 1, 0}), c2 = q.rotate({0, 0, 1});
    return {{c0.x, c1.x, c2.x}, {c0.y, c1.y, c2.y}, {c0.z, c1.z, c2.z}};
  }
  Vec3 apply(const Vec3& v) const { return {dot(row0, v), dot(row1, v), dot(row2, v)}; }
  Vec3 apply_inverse(const Vec3& v) const {
    return row0 * v.x + row1 * v.y + row2 * v.z;
  }
};

}  // namespace plowshare::dem
