#pragma once
// Closest point of a triangle to a point, and which feature of the triangle it lies on. The
// feature lets the mesh contact filter keep one contact where a sphere touches several
// triangles across a shared edge or vertex.
#include <cstdint>

#include "dem/Vec3.h"

namespace plowshare::dem {

// edge_ab joins vertices 0 and 1, edge_bc 1 and 2, edge_ca 2 and 0.
enum class TriangleFeature : std::uint8_t { face, edge_ab, edge_bc, edge_ca, vertex_a, vertex_b, vertex_c };

struct TrianglePoint {
  Vec3 point;
  TriangleFeature feature = TriangleFeature::face;
};

// Exact region classification (Ericson, Real-Time Collision Detection, 5.1.5): no division
// except for the final barycentric normalisation, so points on the plane of a degenerate-free
// triangle are classified consistently with its neighbours.
TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                        const Vec3& c);

inline bool is_edge(TriangleFeature f) {
  return f == TriangleFeature::edge_ab || f == TriangleFeature::edge_bc ||
         f == TriangleFeature::edge_ca;
}
inline bool is_vertex(TriangleFeature f) {
  return f == TriangleFeature::vertex_a || f == TriangleFeature::vertex_b ||
         f == TriangleFeature::vertex_c;
}

}  // namespace plowshare::dem
