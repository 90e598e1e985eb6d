#pragma once
// Rigid placement of meshes in the shaft frame.
#include "geometry/TriangleMesh.h"

namespace plowshare::geometry {

// Rotates a mesh by angle_deg about the +y shaft axis (positive: in the direction of motion,
// +x towards -z) and moves it along the axis by axial_position_m. A plowshare built by
// build_plowshare placed at 90 deg has its rod pointing down (-z): the most loaded position.
TriangleMesh place_on_shaft(const TriangleMesh& mesh, double angle_deg, double axial_position_m);

Vec3 rotate_about_shaft(const Vec3& p, double angle_rad);

}  // namespace plowshare::geometry
