#pragma once
// Developed coordinates over the drum wall, for parts that follow it (plowshare blades,
// scrapers): a = axial, b = setback (arc length on the circle of radius outer_radius_m,
// counted against the direction of motion from the point at angle lead_rad ahead of +x),
// h = height above that circle, radially inwards. Motion is positive rotation about +y, which
// takes +x towards -z.
#include <cmath>

#include "geometry/Vec3.h"

namespace plowshare::geometry::detail {

struct DrumWallMap {
  double outer_radius_m = 0.24;
  double lead_rad = 0.0;  // angle of b = 0 ahead of the +x axis

  Vec3 to_world(const Vec3& developed) const {
    const double rho = outer_radius_m - developed.z;
    const double phi = lead_rad - developed.y / outer_radius_m;
    return {rho * std::cos(phi), developed.x, -rho * std::sin(phi)};
  }
};

}  // namespace plowshare::geometry::detail
