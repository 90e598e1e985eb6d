#pragma once
// Broad phase for a mesh wall: a uniform grid in the mesh's own frame, each triangle listed
// in the cells its bounding box (grown by a margin) overlaps. Particles are looked up in the
// mesh frame every step, so a mesh that moves fast is never found from a stale list, and a
// mesh much larger than the particles (a drum) costs one cell lookup per particle.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "dem/Vec3.h"

namespace plowshare::dem {

class TriangleGrid {
 public:
  TriangleGrid() = default;
  TriangleGrid(std::span<const Vec3> vertices,
               std::span<const std::array<std::uint32_t, 3>> triangles, double cell_size_m,
               double margin_m);

  // Every triangle that may lie within radius_m of centre (a superset: those whose bounding box
  // is within reach), each once, ascending.
  // `out` is cleared first; it allocates only while growing past its capacity.
  void query(const Vec3& centre, double radius_m, std::vector<std::uint32_t>& out) const;
  std::size_t cell_count() const { return cells_begin_.empty() ? 0 : cells_begin_.size() - 1; }

 private:
  bool cell_range(const Vec3& lo, const Vec3& hi, std::array<long, 3>& a, std::array<long, 3>& b) const;

  Vec3 origin_;
  double cell_ = 1.0;
  std::array<long, 3> dims_{0, 0, 0};
  std::vector<std::uint32_t> cells_begin_, cell_triangles_;  // CSR over cells
  std::vector<std::array<Vec3, 2>> triangle_box_;            // per triangle: lo, hi
};

}  // namespace plowshare::dem
