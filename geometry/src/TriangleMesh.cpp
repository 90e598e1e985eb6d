#include "geometry/TriangleMesh.h"

#include <algorithm>

namespace plowshare::geometry {

std::uint16_t TriangleMesh::patch_index(const std::string& name) {
  auto it = std::find(patch_names.begin(), patch_names.end(), name);
  if (it != patch_names.end()) return static_cast<std::uint16_t>(it - patch_names.begin());
  patch_names.push_back(name);
  return static_cast<std::uint16_t>(patch_names.size() - 1);
}

const std::string& TriangleMesh::patch_of(std::size_t f) const {
  static const std::string unlabelled = "unlabelled";
  if (face_patch.empty()) return unlabelled;
  return patch_names.at(face_patch.at(f));
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(vertices.size());
  const bool labelled = is_labelled() || other.is_labelled() || triangles.empty();
  if (labelled && face_patch.size() < triangles.size()) {
    face_patch.resize(triangles.size(), patch_index("unlabelled"));
  }
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (std::size_t f = 0; f < other.triangles.size(); ++f) {
    const auto& t = other.triangles[f];
    triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    if (labelled) face_patch.push_back(patch_index(other.patch_of(f)));
  }
}

}  // namespace plowshare::geometry
