#pragma once
// Simple closed solids in the shaft frame (axis +y): the drum of a cell, the shaft, boxes.
// All are outward oriented solids; a drum used as a container wall is the inside of its solid.
#include "geometry/TriangleMesh.h"

namespace plowshare::geometry {

// Axis-aligned box centred at centre; each face split into cells of at most max_edge_m.
TriangleMesh make_box_mesh(const Vec3& centre, const Vec3& size_m, double max_edge_m,
                           const std::string& label = "box");

// Closed cylinder about the +y axis through (0, 0, 0) from y = y_min_m to y_min_m + length_m.
// Labels: <label>_wall, <label>_end_min, <label>_end_max.
TriangleMesh make_cylinder_mesh(double radius_m, double y_min_m, double length_m,
                                int segments, double max_axial_edge_m, const std::string& label);

// The drum of the single-plowshare cell (radius 0.25 m, length 0.4 m by default), y in [0, L].
TriangleMesh make_drum_mesh(double radius_m = 0.25, double length_m = 0.40, int segments = 128);
// The shaft along the drum axis.
TriangleMesh make_shaft_mesh(double radius_m, double length_m, int segments = 32);

}  // namespace plowshare::geometry
