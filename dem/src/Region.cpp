#include "dem/Region.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace plowshare::dem {

bool Region::contains(const Vec3& p, double m) const {
  if (shape == Shape::box)
    return p.x >= min_m.x + m && p.x <= max_m.x - m && p.y >= min_m.y + m &&
           p.y <= max_m.y - m && p.z >= min_m.z + m && p.z <= max_m.z - m;
  const Vec3 u = axis_direction * (1.0 / norm(axis_direction));
  const Vec3 d = p - axis_start_m;
  const double a = dot(d, u);
  if (a < m || a > length_m - m) return false;
  const double rr = radius_m - m;
  return rr >= 0.0 && norm2(d - a * u) <= rr * rr;
}

void Region::bounds(Vec3& lo, Vec3& hi) const {
  if (shape == Shape::box) {
    lo = min_m;
    hi = max_m;
    return;
  }
  const Vec3 u = axis_direction * (1.0 / norm(axis_direction));
  const Vec3 e = axis_start_m + length_m * u;
  // Disc extent along each axis: r sqrt(1 - u_k^2).
  const Vec3 ext{radius_m * std::sqrt(std::max(0.0, 1 - u.x * u.x)),
                 radius_m * std::sqrt(std::max(0.0, 1 - u.y * u.y)),
                 radius_m * std::sqrt(std::max(0.0, 1 - u.z * u.z))};
  lo = {std::min(axis_start_m.x, e.x) - ext.x, std::min(axis_start_m.y, e.y) - ext.y,
        std::min(axis_start_m.z, e.z) - ext.z};
  hi = {std::max(axis_start_m.x, e.x) + ext.x, std::max(axis_start_m.y, e.y) + ext.y,
        std::max(axis_start_m.z, e.z) + ext.z};
}

double Region::volume_m3() const {
  if (shape == Shape::box)
    return (max_m.x - min_m.x) * (max_m.y - min_m.y) * (max_m.z - min_m.z);
  return std::numbers::pi * radius_m * radius_m * length_m;
}

ErrorText Region::validate() const {
  if (shape == Shape::box) {
    if (!(max_m.x > min_m.x && max_m.y > min_m.y && max_m.z > min_m.z))
      return "region max must exceed min on every axis";
  } else {
    if (!(radius_m > 0.0 && length_m > 0.0)) return "region radius and length must be > 0";
    if (!(norm(axis_direction) > 0.0)) return "region axis must be non-zero";
  }
  return std::nullopt;
}

}  // namespace plowshare::dem
