#pragma once
// The support rod (arm): a straight radial prism from the shaft to the back of the blade, with
// a rectangular or symmetric NACA 4-digit cross-section whose leading edge faces the motion.
#include <vector>

#include "BladeLayout.h"
#include "geometry/PlowshareParameters.h"
#include "geometry/TriangleMesh.h"

namespace plowshare::geometry::detail {

// Cross-section polygon, counter-clockwise in (t, a): t along the motion (leading edge at
// +chord/2), a along the axis.
std::vector<Point2> rod_cross_section(const PlowshareParameters& p);
// Half-thickness of a symmetric NACA 4-digit section at chord fraction x (closed trailing edge).
double naca_half_thickness(double thickness_over_chord, double x);

TriangleMesh build_support_rod(const PlowshareParameters& p, const BladeLayout& layout);

}  // namespace plowshare::geometry::detail
