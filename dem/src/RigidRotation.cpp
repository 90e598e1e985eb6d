#include "dem/RigidRotation.h"

namespace plowshare::dem {
namespace {

// Exact free rotation about principal axis k for time h.
void rotate_about_axis(int k, double h, Quaternion& q, Vec3& pi, const Vec3& inertia) {
  const double moment = k == 0 ? inertia.x : k == 1 ? inertia.y : inertia.z;
  const double component = k == 0 ? pi.x : k == 1 ? pi.y : pi.z;
  const double theta = h * component / moment;
  const double c = std::cos(theta), s = std::sin(theta);
  // pi <- R_k(-theta) pi
  if (k == 0) {
    pi = {pi.x, c * pi.y + s * pi.z, -s * pi.y + c * pi.z};
  } else if (k == 1) {
    pi = {c * pi.x - s * pi.z, pi.y, s * pi.x + c * pi.z};
  } else {
    pi = {c * pi.x + s * pi.y, -s * pi.x + c * pi.y, pi.z};
  }
  const Vec3 axis{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
  q = q * Quaternion::about(axis, theta);
}

}  // namespace

void free_rotation_step(Quaternion& q, Vec3& pi, const Vec3& inertia, double dt) {
  rotate_about_axis(0, 0.5 * dt, q, pi, inertia);
  rotate_about_axis(1, 0.5 * dt, q, pi, inertia);
  rotate_about_axis(2, dt, q, pi, inertia);
  rotate_about_axis(1, 0.5 * dt, q, pi, inertia);
  rotate_about_axis(0, 0.5 * dt, q, pi, inertia);
  q = q.normalized();
}

}  // namespace plowshare::dem
