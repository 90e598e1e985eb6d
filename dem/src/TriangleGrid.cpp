#include "dem/TriangleGrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plowshare::dem {

TriangleGrid::TriangleGrid(std::span<const Vec3> v, std::span<const std::array<std::uint32_t, 3>> t,
                           double cell_size_m, double margin_m)
    : cell_(cell_size_m) {
  if (!(cell_size_m > 0.0) || v.empty()) throw std::invalid_argument("TriangleGrid: bad cell size or empty mesh");
  Vec3 lo = v[0], hi = v[0];
  for (const auto& p : v) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 m{margin_m, margin_m, margin_m};
  origin_ = lo - m;
  const Vec3 span = hi + m - origin_;
  dims_ = {std::max(1L, long(std::ceil(span.x / cell_))), std::max(1L, long(std::ceil(span.y / cell_))),
           std::max(1L, long(std::ceil(span.z / cell_)))};
  const std::size_t cells = std::size_t(dims_[0]) * dims_[1] * dims_[2];
  if (cells > 50'000'000) throw std::invalid_argument("TriangleGrid: cell size too small for the mesh");
  std::vector<std::uint32_t> count(cells + 1, 0);
  triangle_box_.reserve(t.size());
  for (const auto& f : t) {
    Vec3 a = v[f[0]], b = v[f[0]];
    for (int k = 1; k < 3; ++k) {
      a = {std::min(a.x, v[f[k]].x), std::min(a.y, v[f[k]].y), std::min(a.z, v[f[k]].z)};
      b = {std::max(b.x, v[f[k]].x), std::max(b.y, v[f[k]].y), std::max(b.z, v[f[k]].z)};
    }
    triangle_box_.push_back({a, b});
  }
  auto for_cells = [&](std::uint32_t tri, auto&& visit) {
    const auto& [a, b] = triangle_box_[tri];
    std::array<long, 3> c0, c1;
    if (!cell_range(a - m, b + m, c0, c1)) return;
    for (long i = c0[0]; i <= c1[0]; ++i)
      for (long j = c0[1]; j <= c1[1]; ++j)
        for (long k = c0[2]; k <= c1[2]; ++k) visit(std::size_t((i * dims_[1] + j) * dims_[2] + k));
  };
  for (std::uint32_t tri = 0; tri < t.size(); ++tri) for_cells(tri, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  cells_begin_ = count;
  cell_triangles_.resize(count.back());
  std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
  for (std::uint32_t tri = 0; tri < t.size(); ++tri) for_cells(tri, [&](std::size_t c) { cell_triangles_[fill[c]++] = tri; });
}

bool TriangleGrid::cell_range(const Vec3& lo, const Vec3& hi, std::array<long, 3>& a,
                              std::array<long, 3>& b) const {
  const double l[3] = {lo.x - origin_.x, lo.y - origin_.y, lo.z - origin_.z};
  const double h[3] = {hi.x - origin_.x, hi.y - origin_.y, hi.z - origin_.z};
  for (int d = 0; d < 3; ++d) {
    // A box touching the grid's far face (a flat mesh lies exactly on it) still maps to the
    // last cell; only boxes wholly outside the grid map to none.
    if (h[d] < 0.0 || l[d] > dims_[d] * cell_) return false;
    a[d] = std::clamp(long(std::floor(l[d] / cell_)), 0L, dims_[d] - 1);
    b[d] = std::clamp(long(std::floor(h[d] / cell_)), 0L, dims_[d] - 1);
  }
  return true;
}

void TriangleGrid::query(const Vec3& centre, double radius, std::vector<std::uint32_t>& out) const {
  out.clear();
  // Most triangles of the cells around a sphere are out of reach (box_within), and they are
  // left out before the sort and the closest-point test.
  visit_in_reach(centre, radius, [&](std::uint32_t tri) {
    out.push_back(tri);
    return false;
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace plowshare::dem
