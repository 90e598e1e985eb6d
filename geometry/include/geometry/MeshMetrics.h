#pragma once
// Measurements of a mesh in the shaft frame. Definitions (also in docs/geometry.md):
// - working_area_m2: summed area of the working-surface patches (left_face, right_face, nose,
//   rear_surface, lobe_left, lobe_right); for an unlabelled mesh, of the faces whose outward
//   normal points along the direction of motion (axis x radius, positive rotation).
// - axial_width_m: extent of the whole mesh along the shaft axis.
// - radial_min_m / radial_max_m: smallest / largest vertex distance from the shaft axis.
// - working_lever_arm_m: area-weighted mean distance of the working faces from the axis.
// - volume_m3 and centroid_m: of the enclosed solid (divergence theorem; closed meshes only).
#include <string>
#include <vector>

#include "geometry/TriangleMesh.h"

namespace plowshare::geometry {

struct ShaftAxis {
  Vec3 origin{0.0, 0.0, 0.0};
  Vec3 direction{0.0, 1.0, 0.0};  // unit vector; rotation is positive about it
};

struct PatchArea {
  std::string name;
  double area_m2 = 0.0;
  bool working = false;
};

struct MeshMetrics {
  std::size_t vertex_count = 0;
  std::size_t face_count = 0;
  double total_area_m2 = 0.0;
  std::vector<PatchArea> patch_areas;
  double working_area_m2 = 0.0;
  std::string working_area_basis;  // "patch labels" or "front-facing faces"
  double axial_min_m = 0.0;
  double axial_max_m = 0.0;
  double axial_width_m = 0.0;
  double radial_min_m = 0.0;
  double radial_max_m = 0.0;
  double volume_m3 = 0.0;
  Vec3 centroid_m;
  double working_lever_arm_m = 0.0;
};

MeshMetrics compute_mesh_metrics(const TriangleMesh& mesh, const ShaftAxis& axis = {});

}  // namespace plowshare::geometry
