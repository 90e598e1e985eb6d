#include "geometry/InsideTest.h"

#include <algorithm>
#include <cmath>

namespace plowshare::geometry {
namespace {

// Lattice points and mesh vertices both sit on round numbers; a ray shifted by an odd amount
// never runs exactly along an edge or through a vertex in practice.
constexpr double kShiftX_m = 1.2345678e-9;
constexpr double kShiftY_m = 2.3456789e-9;

double edge(double ax, double ay, double bx, double by, double px, double py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

}  // namespace

InsideTest::InsideTest(const TriangleMesh& m, int cells_across) : mesh_(m), cells_(std::max(1, cells_across)) {
  if (mesh_.vertices.empty()) return;
  lo_ = hi_ = mesh_.vertices.front();
  for (const auto& v : mesh_.vertices) {
    lo_ = {std::min(lo_.x, v.x), std::min(lo_.y, v.y), std::min(lo_.z, v.z)};
    hi_ = {std::max(hi_.x, v.x), std::max(hi_.y, v.y), std::max(hi_.z, v.z)};
  }
  cell_x_ = std::max(1e-12, (hi_.x - lo_.x) / cells_);
  cell_y_ = std::max(1e-12, (hi_.y - lo_.y) / cells_);
  auto cell_range = [&](const std::array<std::uint32_t, 3>& t, int& x0, int& x1, int& y0, int& y1) {
    double ax = INFINITY, bx = -INFINITY, ay = INFINITY, by = -INFINITY;
    for (auto k : t) {
      ax = std::min(ax, mesh_.vertices[k].x);
      bx = std::max(bx, mesh_.vertices[k].x);
      ay = std::min(ay, mesh_.vertices[k].y);
      by = std::max(by, mesh_.vertices[k].y);
    }
    x0 = std::clamp(int((ax - lo_.x) / cell_x_), 0, cells_ - 1);
    x1 = std::clamp(int((bx - lo_.x) / cell_x_), 0, cells_ - 1);
    y0 = std::clamp(int((ay - lo_.y) / cell_y_), 0, cells_ - 1);
    y1 = std::clamp(int((by - lo_.y) / cell_y_), 0, cells_ - 1);
  };
  std::vector<std::uint32_t> count(std::size_t(cells_) * cells_ + 1, 0);
  for (const auto& t : mesh_.triangles) {
    int x0, x1, y0, y1;
    cell_range(t, x0, x1, y0, y1);
    for (int j = y0; j <= y1; ++j)
      for (int i = x0; i <= x1; ++i) ++count[std::size_t(j) * cells_ + i + 1];
  }
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  start_ = count;
  faces_.resize(count.back());
  for (std::uint32_t f = 0; f < mesh_.triangles.size(); ++f) {
    int x0, x1, y0, y1;
    cell_range(mesh_.triangles[f], x0, x1, y0, y1);
    for (int j = y0; j <= y1; ++j)
      for (int i = x0; i <= x1; ++i) faces_[count[std::size_t(j) * cells_ + i]++] = f;
  }
}

bool InsideTest::inside(const Vec3& point) const {
  const double px = point.x + kShiftX_m, py = point.y + kShiftY_m;
  if (mesh_.vertices.empty() || px < lo_.x || px > hi_.x || py < lo_.y || py > hi_.y || point.z > hi_.z) return false;
  const int i = std::clamp(int((px - lo_.x) / cell_x_), 0, cells_ - 1);
  const int j = std::clamp(int((py - lo_.y) / cell_y_), 0, cells_ - 1);
  const std::size_t c = std::size_t(j) * cells_ + i;
  int crossings = 0;
  for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
    const auto& t = mesh_.triangles[faces_[k]];
    const Vec3 &a = mesh_.vertices[t[0]], &b = mesh_.vertices[t[1]], &d = mesh_.vertices[t[2]];
    const double w0 = edge(b.x, b.y, d.x, d.y, px, py);
    const double w1 = edge(d.x, d.y, a.x, a.y, px, py);
    const double w2 = edge(a.x, a.y, b.x, b.y, px, py);
    const bool all_positive = w0 > 0.0 && w1 > 0.0 && w2 > 0.0;
    const bool all_negative = w0 < 0.0 && w1 < 0.0 && w2 < 0.0;
    if (!all_positive && !all_negative) continue;
    const double z = (w0 * a.z + w1 * b.z + w2 * d.z) / (w0 + w1 + w2);
    if (z > point.z) ++crossings;
  }
  return crossings % 2 == 1;
}

}  // namespace plowshare::geometry
