#include "dem/MeshContactFilter.h"

#include <algorithm>

namespace plowshare::dem {
namespace {

int edge_index(TriangleFeature f) {
  return f == TriangleFeature::edge_ab ? 0 : f == TriangleFeature::edge_bc ? 1 : 2;
}
int vertex_index(TriangleFeature f) {
  return f == TriangleFeature::vertex_a ? 0 : f == TriangleFeature::vertex_b ? 1 : 2;
}

// True when every face in `faces` is a candidate whose closest point is `point`.
bool all_faces_agree(std::span<const std::uint32_t> faces,
                     std::span<const MeshContactCandidate> c, const Vec3& point, double tol) {
  for (auto f : faces) {
    bool agrees = false;
    for (const auto& other : c) {
      if (other.triangle == f) {
        agrees = norm(other.point - point) <= tol;
        break;
      }
    }
    if (!agrees) return false;
  }
  return true;
}

}  // namespace

std::size_t filter_mesh_contacts(const TriangleMeshTopology& topo,
                                 std::span<MeshContactCandidate> c, double tol) {
  // Decide first, on the untouched list, then compact: the test reads other candidates.
  // The flags live in the distance sign to avoid allocation: a rejected candidate gets -1.
  for (auto& cand : c) {
    bool real = true;
    if (is_edge(cand.feature)) {
      const std::uint32_t e = topo.edge_of(cand.triangle, edge_index(cand.feature));
      real = all_faces_agree(topo.faces_of_edge(e), c, cand.point, tol);
    } else if (is_vertex(cand.feature)) {
      const std::uint32_t v = topo.vertex_of(cand.triangle, vertex_index(cand.feature));
      real = all_faces_agree(topo.faces_of_vertex(v), c, cand.point, tol);
    }
    if (!real) cand.distance_m = -1.0 - cand.distance_m;
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].distance_m < 0.0) continue;
    bool repeated = false;
    for (std::size_t k = 0; k < kept && !repeated; ++k) {
      repeated = norm(c[k].point - c[i].point) <= tol;
    }
    if (!repeated) c[kept++] = c[i];
  }
  return kept;
}

}  // namespace plowshare::dem
