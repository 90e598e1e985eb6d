#include "OrientSolid.h"

#include <utility>

namespace plowshare::geometry::detail {

double signed_volume(const TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    six_volume += dot(mesh.vertices[t[0]], cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
  }
  return six_volume / 6.0;
}

void orient_outward(TriangleMesh& mesh) {
  if (signed_volume(mesh) >= 0.0) return;
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

}  // namespace plowshare::geometry::detail
