#pragma once
// The plain mesh every room exchanges: indexed triangles with one patch label per face.
// Patch labels let force maps be summed per named surface (left_face, lobe_right, rod, ...).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/Vec3.h"

namespace plowshare::geometry {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // face_patch[f] indexes patch_names; empty face_patch means "unlabelled".
  std::vector<std::uint16_t> face_patch;
  std::vector<std::string> patch_names;

  std::size_t face_count() const { return triangles.size(); }
  bool is_labelled() const { return !face_patch.empty(); }
  // Index of a patch name, adding it when new.
  std::uint16_t patch_index(const std::string& name);
  // Name of the patch of face f ("unlabelled" when the mesh carries no labels).
  const std::string& patch_of(std::size_t f) const;
  // Appends another mesh, merging patch names by name.
  void append(const TriangleMesh& other);
};

}  // namespace plowshare::geometry
