#pragma once
// Boolean union of closed, labelled solids. Each face of the result keeps the patch label of
// the input face it lies on.
#include <vector>

#include "geometry/TriangleMesh.h"

namespace plowshare::geometry::detail {

// Parts must each be closed, outward oriented and free of self-intersections. When two input
// faces overlap (coplanar), the label of the earlier part wins. Throws GeometryError when the
// union would not be a 2-manifold solid (parts touching along an edge or at a point).
TriangleMesh union_of_solids(const std::vector<TriangleMesh>& parts);

}  // namespace plowshare::geometry::detail
