#include "SupportRod.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "OrientSolid.h"

namespace plowshare::geometry::detail {

double naca_half_thickness(double tc, double x) {
  // Closed trailing edge variant of the 4-digit polynomial (last coefficient -0.1036).
  return 5.0 * tc *
         (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
          0.1036 * x * x * x * x);
}

std::vector<Point2> rod_cross_section(const PlowshareParameters& p) {
  const double c = p.rod_chord_m;
  const double w = p.rod_thickness_m;
  if (p.rod_profile == RodProfile::rectangular) {
    return {{-0.5 * c, -0.5 * w}, {0.5 * c, -0.5 * w}, {0.5 * c, 0.5 * w}, {-0.5 * c, 0.5 * w}};
  }
  // Cosine spacing clusters points at the rounded leading edge.
  const int n = 14;
  const double tc = w / c;
  std::vector<Point2> upper;
  for (int i = 1; i < n; ++i) {
    const double x = 0.5 * (1.0 - std::cos(std::numbers::pi * i / n));
    upper.push_back({0.5 * c - x * c, naca_half_thickness(tc, x) * c});
  }
  std::vector<Point2> poly;
  poly.push_back({0.5 * c, 0.0});  // leading edge
  for (const auto& q : upper) poly.push_back({q.u, -q.v});
  poly.push_back({-0.5 * c, 0.0});  // trailing edge
  for (auto it = upper.rbegin(); it != upper.rend(); ++it) poly.push_back(*it);
  return poly;
}

TriangleMesh build_support_rod(const PlowshareParameters& p, const BladeLayout& layout) {
  (void)layout;  // the rod defines the frame: it lies on +x
  const auto section = rod_cross_section(p);
  const auto m = static_cast<std::uint32_t>(section.size());
  const double r0 = p.mounting_radius_m;
  const double r1 = p.mounting_radius_m + p.rod_length_m;
  const int rings = std::max(2, static_cast<int>(std::ceil((r1 - r0) / p.mesh_size_m)) + 1);

  TriangleMesh mesh;
  const auto rod = mesh.patch_index("rod");
  // World point of section point q at radius r: motion (+t) is -z, the axis is +y.
  auto world = [](double r, const Point2& q) { return Vec3{r, q.v, -q.u}; };
  for (int k = 0; k < rings; ++k) {
    const double r = r0 + (r1 - r0) * k / (rings - 1);
    for (const auto& q : section) mesh.vertices.push_back(world(r, q));
  }
  for (int k = 0; k + 1 < rings; ++k) {
    for (std::uint32_t i = 0; i < m; ++i) {
      const std::uint32_t a = k * m + i;
      const std::uint32_t b = k * m + (i + 1) % m;
      mesh.triangles.push_back({a, b, b + m});
      mesh.triangles.push_back({a, b + m, a + m});
    }
  }
  // Caps: fans from the section centre (the sections are convex).
  const auto inner_centre = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back({r0, 0.0, 0.0});
  const auto outer_centre = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back({r1, 0.0, 0.0});
  const std::uint32_t last = (rings - 1) * m;
  for (std::uint32_t i = 0; i < m; ++i) {
    mesh.triangles.push_back({inner_centre, (i + 1) % m, i});
    mesh.triangles.push_back({outer_centre, last + i, last + (i + 1) % m});
  }
  mesh.face_patch.assign(mesh.triangles.size(), rod);
  orient_outward(mesh);
  return mesh;
}

}  // namespace plowshare::geometry::detail
