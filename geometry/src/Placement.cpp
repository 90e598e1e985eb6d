#include "geometry/Placement.h"

#include <cmath>
#include <numbers>

namespace plowshare::geometry {

Vec3 rotate_about_shaft(const Vec3& p, double angle) {
  // Positive rotation about +y takes +x towards -z.
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * p.x + s * p.z, p.y, -s * p.x + c * p.z};
}

TriangleMesh place_on_shaft(const TriangleMesh& mesh, double angle_deg, double axial_position) {
  TriangleMesh out = mesh;
  const double angle = angle_deg * std::numbers::pi / 180.0;
  for (auto& v : out.vertices) {
    v = rotate_about_shaft(v, angle);
    v.y += axial_position;
  }
  return out;
}

}  // namespace plowshare::geometry
