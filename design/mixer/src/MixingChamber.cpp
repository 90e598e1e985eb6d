#include "design/mixer/MixingChamber.h"

#include <algorithm>
#include <cmath>

namespace plowshare::design::mixer {

using dem::Vec3;

bool MixingChamber::contains(const Vec3& x) const {
  const Vec3 d = axis_direction * (1.0 / norm(axis_direction));
  const Vec3 r = x - axis_start_m;
  const double t = dot(r, d);
  if (t < 0.0 || t > length_m) return false;
  return norm2(r - t * d) <= radius_m * radius_m;
}

void MixingChamber::bounds(Vec3& lo, Vec3& hi) const {
  const Vec3 d = axis_direction * (1.0 / norm(axis_direction));
  const Vec3 end = axis_start_m + length_m * d;
  // A disc of radius r normal to d reaches r sqrt(1 - d_k^2) along axis k.
  const Vec3 reach{radius_m * std::sqrt(std::max(0.0, 1.0 - d.x * d.x)),
                   radius_m * std::sqrt(std::max(0.0, 1.0 - d.y * d.y)),
                   radius_m * std::sqrt(std::max(0.0, 1.0 - d.z * d.z))};
  lo = {std::min(axis_start_m.x, end.x) - reach.x, std::min(axis_start_m.y, end.y) - reach.y,
        std::min(axis_start_m.z, end.z) - reach.z};
  hi = {std::max(axis_start_m.x, end.x) + reach.x, std::max(axis_start_m.y, end.y) + reach.y,
        std::max(axis_start_m.z, end.z) + reach.z};
}

}  // namespace plowshare::design::mixer
