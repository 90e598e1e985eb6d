#include "geometry/Primitives.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "OrientSolid.h"

namespace plowshare::geometry {

TriangleMesh make_box_mesh(const Vec3& centre, const Vec3& size, double max_edge,
                           const std::string& label) {
  TriangleMesh mesh;
  const auto id = mesh.patch_index(label);
  const double half[3] = {0.5 * size.x, 0.5 * size.y, 0.5 * size.z};
  int cells[3];
  for (int k = 0; k < 3; ++k) cells[k] = std::max(1, static_cast<int>(std::ceil(2 * half[k] / max_edge - 1e-9)));
  auto unit = [](int k) {
    Vec3 e{};
    (k == 0 ? e.x : k == 1 ? e.y : e.z) = 1.0;
    return e;
  };
  // Each face is its own grid; grids of neighbouring faces share their border points because
  // both use the same cell counts, and duplicates are merged below.
  std::vector<Vec3> pts;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    for (int sign : {-1, 1}) {
      const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
      for (int i = 0; i <= cells[a]; ++i) {
        for (int j = 0; j <= cells[b]; ++j) {
          Vec3 p = centre + unit(k) * (sign * half[k]) +
                   unit(a) * (-half[a] + 2 * half[a] * i / cells[a]) +
                   unit(b) * (-half[b] + 2 * half[b] * j / cells[b]);
          mesh.vertices.push_back(p);
        }
      }
      const int stride = cells[b] + 1;
      for (int i = 0; i < cells[a]; ++i) {
        for (int j = 0; j < cells[b]; ++j) {
          const std::uint32_t p00 = base + i * stride + j, p10 = p00 + stride, p01 = p00 + 1,
                              p11 = p10 + 1;
          // (a, b, k) is right-handed, so counter-clockwise in (a, b) faces +k.
          if (sign > 0) {
            mesh.triangles.push_back({p00, p10, p11});
            mesh.triangles.push_back({p00, p11, p01});
          } else {
            mesh.triangles.push_back({p00, p11, p10});
            mesh.triangles.push_back({p00, p01, p11});
          }
        }
      }
    }
  }
  // Merge the coincident border points of neighbouring faces.
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  std::vector<Vec3> unique;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    std::uint32_t found = static_cast<std::uint32_t>(unique.size());
    for (std::uint32_t u = 0; u < unique.size(); ++u) {
      if (norm(unique[u] - mesh.vertices[i]) < 1e-12 * (1.0 + norm(size))) {
        found = u;
        break;
      }
    }
    if (found == unique.size()) unique.push_back(mesh.vertices[i]);
    remap[i] = found;
  }
  mesh.vertices = unique;
  for (auto& t : mesh.triangles) {
    for (auto& v : t) v = remap[v];
  }
  mesh.face_patch.assign(mesh.triangles.size(), id);
  return mesh;
}

TriangleMesh make_cylinder_mesh(double radius, double y_min, double length, int segments,
                                double max_axial_edge, const std::string& label) {
  TriangleMesh mesh;
  const auto wall = mesh.patch_index(label + "_wall");
  const auto end_min = mesh.patch_index(label + "_end_min");
  const auto end_max = mesh.patch_index(label + "_end_max");
  const int rings = std::max(2, static_cast<int>(std::ceil(length / max_axial_edge)) + 1);
  const auto n = static_cast<std::uint32_t>(segments);
  for (int k = 0; k < rings; ++k) {
    const double y = y_min + length * k / (rings - 1);
    for (int i = 0; i < segments; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / segments;
      mesh.vertices.push_back({radius * std::cos(phi), y, radius * std::sin(phi)});
    }
  }
  for (int k = 0; k + 1 < rings; ++k) {
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t a = k * n + i, b = k * n + (i + 1) % n;
      mesh.triangles.push_back({a, b + n, b});
      mesh.face_patch.push_back(wall);
      mesh.triangles.push_back({a, a + n, b + n});
      mesh.face_patch.push_back(wall);
    }
  }
  const auto c0 = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back({0.0, y_min, 0.0});
  const auto c1 = c0 + 1;
  mesh.vertices.push_back({0.0, y_min + length, 0.0});
  const std::uint32_t top = (rings - 1) * n;
  for (std::uint32_t i = 0; i < n; ++i) {
    mesh.triangles.push_back({c0, i, (i + 1) % n});
    mesh.face_patch.push_back(end_min);
    mesh.triangles.push_back({c1, top + (i + 1) % n, top + i});
    mesh.face_patch.push_back(end_max);
  }
  detail::orient_outward(mesh);
  return mesh;
}

TriangleMesh make_drum_mesh(double radius, double length, int segments) {
  return make_cylinder_mesh(radius, 0.0, length, segments, 0.02, "drum");
}

TriangleMesh make_shaft_mesh(double radius, double length, int segments) {
  return make_cylinder_mesh(radius, 0.0, length, segments, 0.02, "shaft");
}

}  // namespace plowshare::geometry
