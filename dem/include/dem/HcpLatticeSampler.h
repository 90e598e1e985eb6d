#pragma once

#include <vector>

#include "dem/Region.h"

namespace plowshare::dem {

// Hexagonal close packing points, as the paper's engine samples them: dx = d,
// dy = d sqrt(3)/2, dz = d sqrt(2/3); odd layers shift y by dy/3, rows with odd (j + k) shift x
// by dx/2. Points whose sphere of radius `margin_m` leaves the region are dropped. With
// spacing 2r the spheres touch (solid fraction 0.74); larger spacings give looser fills.
std::vector<Vec3> hcp_lattice(const Region& region, double spacing_m, double margin_m);

// About how many sites a close packing of this spacing has in this volume (sqrt(2) / d^3 per
// unit volume): a set-up's size, estimated before any memory is taken for it.
inline double hcp_sites_in(double volume_m3, double spacing_m) {
  return volume_m3 * 1.4142135623730951 / (spacing_m * spacing_m * spacing_m);
}

}  // namespace plowshare::dem
