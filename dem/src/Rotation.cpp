#include "dem/Rotation.h"

#include <cmath>

namespace plowshare::dem {

Rotation Rotation::about(const Vec3& u, double a) {
  const double c = std::cos(a);
  const double s = std::sin(a);
  const double t = 1.0 - c;
  Rotation r;
  r.row0 = {c + u.x * u.x * t, u.x * u.y * t - u.z * s, u.x * u.z * t + u.y * s};
  r.row1 = {u.y * u.x * t + u.z * s, c + u.y * u.y * t, u.y * u.z * t - u.x * s};
  r.row2 = {u.z * u.x * t - u.y * s, u.z * u.y * t + u.x * s, c + u.z * u.z * t};
  return r;
}

}  // namespace plowshare::dem
