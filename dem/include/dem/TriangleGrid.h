#pragma once
// Broad phase for a mesh wall: a uniform grid in the mesh's own frame, each triangle listed
// in the cells its bounding box (grown by a margin) overlaps. Particles are looked up in the
// mesh frame every step, so a mesh that moves fast is never found from a stale list, and a
// mesh much larger than the particles (a drum) costs one cell lookup per particle.
#include <array>
#include <cmath>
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
  // Whether accept(triangle) holds for one of the triangles query would return (some may be
  // offered twice; no order): stops at the first, with no sort and no list.
  template <class Accept>
  bool any_of(const Vec3& centre, double radius_m, Accept&& accept) const {
    return visit_in_reach(centre, radius_m, accept);
  }
  std::size_t cell_count() const { return cells_begin_.empty() ? 0 : cells_begin_.size() - 1; }

 private:
  bool cell_range(const Vec3& lo, const Vec3& hi, std::array<long, 3>& a, std::array<long, 3>& b) const;
  // A centre farther than the reach from a triangle's box along one axis is farther than the
  // reach from the triangle. The margin (1e-9 of the radius and 1e-12 of the coordinates, whose
  // size sets the rounding) keeps every triangle an exact distance test could let through
  // despite its rounding, so the contacts found are the same to the bit.
  static double reach_m(const Vec3& centre, double radius_m) {
    return radius_m * (1.0 + 1e-9) + 1e-12 * (std::fabs(centre.x) + std::fabs(centre.y) + std::fabs(centre.z));
  }
  // Offers visit(triangle) every triangle whose box is within reach, in the cells around the
  // centre (a triangle spanning several cells more than once); stops when visit returns true.
  template <class Visit>
  bool visit_in_reach(const Vec3& centre, double radius_m, Visit&& visit) const {
    std::array<long, 3> a, b;
    const Vec3 r{radius_m, radius_m, radius_m};
    if (!cell_range(centre - r, centre + r, a, b)) return false;
    const double reach = reach_m(centre, radius_m);
    for (long i = a[0]; i <= b[0]; ++i)
      for (long j = a[1]; j <= b[1]; ++j)
        for (long k = a[2]; k <= b[2]; ++k) {
          const std::size_t c = std::size_t((i * dims_[1] + j) * dims_[2] + k);
          for (std::uint32_t q = cells_begin_[c]; q < cells_begin_[c + 1]; ++q) {
            const std::uint32_t tri = cell_triangles_[q];
            if (box_within(tri, centre, reach) && visit(tri)) return true;
          }
        }
    return false;
  }
  bool box_within(std::uint32_t tri, const Vec3& centre, double reach_m) const {
    const auto& [lo, hi] = triangle_box_[tri];
    return !(centre.x < lo.x - reach_m || centre.x > hi.x + reach_m || centre.y < lo.y - reach_m ||
             centre.y > hi.y + reach_m || centre.z < lo.z - reach_m || centre.z > hi.z + reach_m);
  }

  Vec3 origin_;
  double cell_ = 1.0;
  std::array<long, 3> dims_{0, 0, 0};
  std::vector<std::uint32_t> cells_begin_, cell_triangles_;  // CSR over cells
  std::vector<std::array<Vec3, 2>> triangle_box_;            // per triangle: lo, hi
};

}  // namespace plowshare::dem
