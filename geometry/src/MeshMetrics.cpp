#include "geometry/MeshMetrics.h"

#include <algorithm>
#include <limits>

#include "geometry/PlowshareBuilder.h"

namespace plowshare::geometry {

MeshMetrics compute_mesh_metrics(const TriangleMesh& mesh, const ShaftAxis& axis) {
  MeshMetrics m;
  m.vertex_count = mesh.vertices.size();
  m.face_count = mesh.triangles.size();
  const Vec3 e = normalized(axis.direction);
  auto axial = [&](const Vec3& p) { return dot(p - axis.origin, e); };
  auto radial_vector = [&](const Vec3& p) {
    const Vec3 d = p - axis.origin;
    return d - e * dot(d, e);
  };

  m.axial_min_m = std::numeric_limits<double>::infinity();
  m.axial_max_m = -m.axial_min_m;
  m.radial_min_m = std::numeric_limits<double>::infinity();
  m.radial_max_m = 0.0;
  for (const auto& v : mesh.vertices) {
    m.axial_min_m = std::min(m.axial_min_m, axial(v));
    m.axial_max_m = std::max(m.axial_max_m, axial(v));
    const double r = norm(radial_vector(v));
    m.radial_min_m = std::min(m.radial_min_m, r);
    m.radial_max_m = std::max(m.radial_max_m, r);
  }
  if (mesh.vertices.empty()) m.axial_min_m = m.axial_max_m = m.radial_min_m = 0.0;
  m.axial_width_m = m.axial_max_m - m.axial_min_m;

  const bool labelled = mesh.is_labelled();
  m.working_area_basis = labelled ? "patch labels" : "front-facing faces";
  for (const auto& name : mesh.patch_names) m.patch_areas.push_back({name, 0.0, is_working_patch(name)});
  double six_volume = 0.0;
  Vec3 moment{};
  double lever_sum = 0.0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const Vec3 n2 = cross(b - a, c - a);
    const double area = 0.5 * norm(n2);
    m.total_area_m2 += area;
    const Vec3 centre = (a + b + c) / 3.0;
    bool working = false;
    if (labelled) {
      m.patch_areas[mesh.face_patch[f]].area_m2 += area;
      working = m.patch_areas[mesh.face_patch[f]].working;
    } else {
      const Vec3 motion = cross(e, radial_vector(centre));
      working = dot(n2, motion) > 0.0;
    }
    if (working) {
      m.working_area_m2 += area;
      lever_sum += area * norm(radial_vector(centre));
    }
    // Tetrahedra against the axis origin: volume and first moment of the enclosed solid.
    const Vec3 ao = a - axis.origin, bo = b - axis.origin, co = c - axis.origin;
    const double v6 = dot(ao, cross(bo, co));
    six_volume += v6;
    moment += (ao + bo + co) * (v6 / 4.0);
  }
  m.volume_m3 = six_volume / 6.0;
  m.centroid_m = six_volume != 0.0 ? axis.origin + moment / six_volume : axis.origin;
  m.working_lever_arm_m = m.working_area_m2 > 0.0 ? lever_sum / m.working_area_m2 : 0.0;
  return m;
}

}  // namespace plowshare::geometry
