#include "dem/MeshWall.h"

#include <cmath>

#include "dem/TrianglePoint.h"

namespace plowshare::dem {

ErrorText MeshWallSettings::validate() const {
  const std::string who = "mesh wall '" + name + "': ";
  if (vertices_m.empty() || triangles.empty()) return who + "has no triangles";
  for (std::size_t v = 0; v < vertices_m.size(); ++v) {
    const Vec3& p = vertices_m[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return who + "vertex " + std::to_string(v) + " is not finite";
    }
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (auto v : triangles[t]) {
      if (v >= vertices_m.size()) {
        return who + "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
               " of " + std::to_string(vertices_m.size());
      }
    }
    const auto& f = triangles[t];
    const Vec3 n = cross(vertices_m[f[1]] - vertices_m[f[0]], vertices_m[f[2]] - vertices_m[f[0]]);
    if (!(norm(n) > 0.0)) return who + "triangle " + std::to_string(t) + " has zero area";
  }
  if (!face_patch.empty()) {
    if (face_patch.size() != triangles.size()) return who + "needs one patch label per triangle";
    for (auto p : face_patch) {
      if (p >= patch_names.size()) return who + "patch label " + std::to_string(p) + " has no name";
    }
  }
  if (rotation) {
    if (auto e = rotation->validate()) return who + *e;
    if (!motion.empty()) return who + "give either a rotation or motion phases, not both";
  }
  for (std::size_t k = 0; k < motion.size(); ++k) {
    if (auto e = motion[k].validate()) return who + "motion phase " + std::to_string(k) + ": " + *e;
  }
  return std::nullopt;
}

Result<MeshWallGeometry> MeshWallGeometry::create(const MeshWallSettings& s, double cell_size_m) {
  if (auto e = s.validate()) return Result<MeshWallGeometry>::failure(*e);
  if (!(cell_size_m > 0.0)) return Result<MeshWallGeometry>::failure("mesh wall '" + s.name + "': cell size must be > 0");
  MeshWallGeometry g;
  g.vertices_ = s.vertices_m;
  g.triangles_ = s.triangles;
  // Large meshes with small particles: cap the grid at about 8 M cells by growing the cell.
  Vec3 lo = s.vertices_m[0], hi = lo;
  for (const auto& p : s.vertices_m) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  g.bounding_centre_m_ = 0.5 * (lo + hi);
  for (const auto& p : s.vertices_m)
    g.bounding_radius_m_ = std::max(g.bounding_radius_m_, norm(p - g.bounding_centre_m_));
  g.bounding_radius_m_ *= 1.0 + 1e-12;  // rounding: every vertex strictly inside
  const Vec3 span = hi - lo;
  double cell = cell_size_m;
  while ((span.x / cell + 1) * (span.y / cell + 1) * (span.z / cell + 1) > 8e6) cell *= 1.5;
  g.grid_ = TriangleGrid(g.vertices_, g.triangles_, cell, 0.0);
  g.topology_ = TriangleMeshTopology(g.triangles_, g.vertices_.size());
  return g;
}

std::size_t MeshWallGeometry::sphere_contacts(const Vec3& centre, double radius,
                                              std::span<MeshContactCandidate> out,
                                              std::vector<std::uint32_t>& scratch) const {
  grid_.query(centre, radius, scratch);
  // The filter needs every triangle within reach at once; keep them in `out` while they fit.
  std::size_t n = 0, total = 0;
  for (auto t : scratch) {
    const auto& f = triangles_[t];
    const TrianglePoint q = closest_point_on_triangle(centre, vertices_[f[0]], vertices_[f[1]], vertices_[f[2]]);
    const double d = norm(centre - q.point);
    if (!(d < radius)) continue;
    ++total;
    if (n < out.size()) out[n++] = {t, q.feature, q.point, d};
  }
  if (total > out.size()) return total;  // the caller reports the overflow
  return filter_mesh_contacts(topology_, out.first(n), 1e-9 * radius);
}

bool MeshWallGeometry::within_reach(const Vec3& centre, double radius) const {
  return grid_.any_of(centre, radius, [&](std::uint32_t t) {
    const auto& f = triangles_[t];
    const TrianglePoint q = closest_point_on_triangle(centre, vertices_[f[0]], vertices_[f[1]], vertices_[f[2]]);
    return norm(centre - q.point) <= radius;
  });
}

}  // namespace plowshare::dem
