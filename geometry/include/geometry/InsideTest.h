#pragma once
// Whether points lie inside a closed triangle mesh: the parity of the crossings of a ray from
// the point towards +z, with the triangles binned on a grid over x and y so that a query
// touches only the triangles above and below it. Used to keep initial powder out of a solid.
#include <cstdint>
#include <vector>

#include "geometry/TriangleMesh.h"

namespace plowshare::geometry {

class InsideTest {
 public:
  // The mesh must be closed (watertight); it is copied.
  explicit InsideTest(const TriangleMesh& closed_mesh, int cells_across = 64);
  bool inside(const Vec3& point) const;

 private:
  TriangleMesh mesh_;
  Vec3 lo_, hi_;
  int cells_ = 1;
  double cell_x_ = 1.0, cell_y_ = 1.0;
  std::vector<std::uint32_t> start_;  // per cell, into faces_
  std::vector<std::uint32_t> faces_;
};

}  // namespace plowshare::geometry
