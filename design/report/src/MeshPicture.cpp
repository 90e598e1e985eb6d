#include "design/report/MeshPicture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "design/report/Numbers.h"
#include "design/report/SvgDocument.h"

namespace plowshare::design::report {
namespace {

double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point3 minus(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Point3 unit(const Point3& a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0.0 ? Point3{a[0] / n, a[1] / n, a[2] / n} : a;
}

// Viridis at eight stops, interpolated in sRGB.
constexpr double kStops[8][3] = {{68, 1, 84},    {70, 50, 127},  {54, 92, 141},  {39, 127, 142},
                                 {31, 161, 135}, {74, 194, 109}, {159, 218, 58}, {253, 231, 37}};

std::string rgb(double r, double g, double b, double shade = 1.0) {
  char s[8];
  auto c = [&](double v) { return int(std::clamp(v * shade, 0.0, 255.0) + 0.5); };
  std::snprintf(s, sizeof s, "#%02x%02x%02x", c(r), c(g), c(b));
  return s;
}

void scale_rgb(double f, double out[3]) {
  f = std::clamp(std::isfinite(f) ? f : 0.0, 0.0, 1.0) * 7.0;
  const int k = std::min(6, int(f));
  const double t = f - k;
  for (int i = 0; i < 3; ++i) out[i] = kStops[k][i] + t * (kStops[k + 1][i] - kStops[k][i]);
}

}  // namespace

std::vector<double> triangle_areas_m2(const std::vector<Point3>& vertices,
                                      const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::vector<double> areas;
  areas.reserve(triangles.size());
  for (const auto& t : triangles) {
    const Point3 n = cross(minus(vertices[t[1]], vertices[t[0]]), minus(vertices[t[2]], vertices[t[0]]));
    areas.push_back(0.5 * std::sqrt(dot(n, n)));
  }
  return areas;
}

std::string scale_colour(double f) {
  double c[3];
  scale_rgb(f, c);
  return rgb(c[0], c[1], c[2]);
}

std::string mesh_picture_svg(const MeshPicture& p) {
  if (p.values.size() != p.triangles.size())
    throw std::invalid_argument("mesh picture: " + std::to_string(p.values.size()) + " values for " +
                                std::to_string(p.triangles.size()) + " triangles");
  for (const auto& t : p.triangles)
    for (auto v : t)
      if (v >= p.vertices.size()) throw std::invalid_argument("mesh picture: a triangle names vertex " + std::to_string(v));
  // The scale's top is the 98th percentile, so a few small, hard-hit triangles do not wash out
  // the rest; values above it take the top colour.
  std::vector<double> sorted;
  for (double v : p.values)
    if (std::isfinite(v)) sorted.push_back(v);
  std::sort(sorted.begin(), sorted.end());
  const double top = sorted.empty() ? 1.0 : std::max(sorted[std::size_t(0.98 * double(sorted.size() - 1))], 1e-30);

  const double bar_px = 70.0, margin = 10.0, title_px = 24.0;
  const double width = double(p.views.size()) * p.view_px + bar_px;
  const double height = p.view_px + title_px + 18.0;
  SvgDocument svg(width, height, p.title);
  svg.text({margin, 16.0}, p.title, "start", 13.0);
  for (std::size_t v = 0; v < p.views.size(); ++v) {
    const Point3 right = unit(p.views[v].right), up = unit(p.views[v].up);
    const Point3 into = cross(right, up);  // away from the viewer
    double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
    for (const auto& q : p.vertices) {
      lo_x = std::min(lo_x, dot(q, right)), hi_x = std::max(hi_x, dot(q, right));
      lo_y = std::min(lo_y, dot(q, up)), hi_y = std::max(hi_y, dot(q, up));
    }
    const double span = std::max({hi_x - lo_x, hi_y - lo_y, 1e-12});
    const double scale = (p.view_px - 2.0 * margin) / span;
    const double ox = double(v) * p.view_px + margin + 0.5 * ((p.view_px - 2.0 * margin) - scale * (hi_x - lo_x));
    const double oy = title_px + margin + 0.5 * ((p.view_px - 2.0 * margin) - scale * (hi_y - lo_y));
    auto screen = [&](const Point3& q) { return SvgPoint{ox + scale * (dot(q, right) - lo_x), oy + scale * (hi_y - dot(q, up))}; };
    // Painter's order: the farthest triangles first.
    std::vector<std::size_t> order(p.triangles.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::vector<double> depth(p.triangles.size());
    for (std::size_t t = 0; t < p.triangles.size(); ++t) {
      const auto& tri = p.triangles[t];
      depth[t] = dot(p.vertices[tri[0]], into) + dot(p.vertices[tri[1]], into) + dot(p.vertices[tri[2]], into);
      if (!std::isfinite(depth[t])) depth[t] = 0.0;  // a damaged vertex: drawn (flat), never sorted as NaN
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
    for (std::size_t t : order) {
      const auto& tri = p.triangles[t];
      const Point3 normal = unit(cross(minus(p.vertices[tri[1]], p.vertices[tri[0]]), minus(p.vertices[tri[2]], p.vertices[tri[0]])));
      const double facing = -dot(normal, into);  // 1: faces the viewer
      if (facing <= 0.0) continue;               // a closed mesh's back faces are hidden
      double c[3];
      scale_rgb(p.values[t] / top, c);
      svg.polygon({screen(p.vertices[tri[0]]), screen(p.vertices[tri[1]]), screen(p.vertices[tri[2]])},
                  rgb(c[0], c[1], c[2], 0.55 + 0.45 * facing));
    }
    svg.text({double(v) * p.view_px + 0.5 * p.view_px, height - 4.0}, p.views[v].name, "middle", 11.0);
  }
  // The colour bar.
  const double bx = double(p.views.size()) * p.view_px + 8.0, by = title_px + margin, bh = p.view_px - 2.0 * margin;
  for (int k = 0; k < 32; ++k) svg.rect(bx, by + bh * (1.0 - (k + 1) / 32.0), 14.0, bh / 32.0 + 0.5, scale_colour((k + 0.5) / 32.0));
  svg.rect(bx, by, 14.0, bh, "none", "#666");
  for (int k = 0; k <= 4; ++k)
    svg.text({bx + 18.0, by + bh * (1.0 - k / 4.0) + 4.0}, significant(top * k / 4.0) + (k == 4 ? "+" : ""), "start", 10.0);
  svg.text({bx + 7.0, by + bh + 14.0}, p.value_label, "middle", 10.0);
  return svg.str();
}

}  // namespace plowshare::design::report
