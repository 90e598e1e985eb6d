#pragma once
// Who touches whom in a triangle mesh: unique edges with their faces, and the faces around
// each vertex. Built once per mesh wall; the contact filter reads it every step.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace plowshare::dem {

class TriangleMeshTopology {
 public:
  TriangleMeshTopology() = default;
  TriangleMeshTopology(std::span<const std::array<std::uint32_t, 3>> triangles,
                       std::size_t vertex_count);

  // Edge id of triangle t's edge k (0: vertices 0-1, 1: 1-2, 2: 2-0).
  std::uint32_t edge_of(std::uint32_t t, int k) const { return triangle_edges_[t][k]; }
  std::uint32_t vertex_of(std::uint32_t t, int k) const { return triangles_[t][k]; }
  // Faces sharing an edge (one on a border, two inside a closed mesh, more if non-manifold).
  std::span<const std::uint32_t> faces_of_edge(std::uint32_t e) const;
  std::span<const std::uint32_t> faces_of_vertex(std::uint32_t v) const;
  std::size_t edge_count() const { return edge_begin_.empty() ? 0 : edge_begin_.size() - 1; }

 private:
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<std::array<std::uint32_t, 3>> triangle_edges_;
  std::vector<std::uint32_t> edge_begin_, edge_faces_;      // CSR: faces of each edge
  std::vector<std::uint32_t> vertex_begin_, vertex_faces_;  // CSR: faces of each vertex
};

}  // namespace plowshare::dem
