#pragma once
// Turns a triangle soup read from a file into a closed, outward oriented mesh where possible.
#include <string>
#include <vector>

#include "geometry/TriangleMesh.h"

namespace plowshare::geometry::detail {

// Merges vertices closer than a tolerance relative to the bounding box, drops degenerate and
// duplicate faces, orients consistently, stitches borders and orients outward. Labels follow
// their faces. Throws GeometryError (prefixed with source_name) when the result is open or
// non-manifold.
TriangleMesh repair_triangle_soup(const TriangleMesh& soup, const std::string& source_name,
                                  std::vector<std::string>& repairs);

}  // namespace plowshare::geometry::detail
