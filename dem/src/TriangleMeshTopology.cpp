#include "dem/TriangleMeshTopology.h"

#include <algorithm>
#include <map>
#include <utility>

namespace plowshare::dem {

TriangleMeshTopology::TriangleMeshTopology(std::span<const std::array<std::uint32_t, 3>> triangles,
                                           std::size_t vertex_count)
    : triangles_(triangles.begin(), triangles.end()) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> ids;
  std::vector<std::vector<std::uint32_t>> faces_of_edge;
  triangle_edges_.resize(triangles_.size());
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = triangles_[t][k], w = triangles_[t][(k + 1) % 3];
      const auto key = std::minmax(u, w);
      auto [it, added] = ids.emplace(key, static_cast<std::uint32_t>(faces_of_edge.size()));
      if (added) faces_of_edge.emplace_back();
      faces_of_edge[it->second].push_back(t);
      triangle_edges_[t][k] = it->second;
    }
  }
  edge_begin_.push_back(0);
  for (const auto& faces : faces_of_edge) {
    edge_faces_.insert(edge_faces_.end(), faces.begin(), faces.end());
    edge_begin_.push_back(static_cast<std::uint32_t>(edge_faces_.size()));
  }
  std::vector<std::uint32_t> count(vertex_count + 1, 0);
  for (const auto& t : triangles_) {
    for (auto v : t) ++count[v + 1];
  }
  for (std::size_t v = 0; v < vertex_count; ++v) count[v + 1] += count[v];
  vertex_begin_ = count;
  vertex_faces_.resize(count.back());
  std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    for (auto v : triangles_[t]) vertex_faces_[fill[v]++] = t;
  }
}

std::span<const std::uint32_t> TriangleMeshTopology::faces_of_edge(std::uint32_t e) const {
  return {edge_faces_.data() + edge_begin_[e], edge_faces_.data() + edge_begin_[e + 1]};
}

std::span<const std::uint32_t> TriangleMeshTopology::faces_of_vertex(std::uint32_t v) const {
  return {vertex_faces_.data() + vertex_begin_[v], vertex_faces_.data() + vertex_begin_[v + 1]};
}

}  // namespace plowshare::dem
