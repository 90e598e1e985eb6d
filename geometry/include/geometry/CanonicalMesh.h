#pragma once
// One form for one surface. CGAL's corefinement triangulates the flat regions it cuts in an
// order that follows memory addresses, so the same blade came out with other diagonals in
// another process (a different mesh hash, a different run, a cache miss). The canonical form
// depends only on the vertices and the surface: vertices snapped to a 2^-40 m grid and sorted by
// coordinates, every flat
// region (coplanar faces of one patch) retriangulated by edge flips to its constrained Delaunay
// triangulation, ties broken by a fixed perturbation, triangles listed in sorted order.
#include "geometry/TriangleMesh.h"

namespace plowshare::geometry {

// The mesh must be an oriented 2-manifold (each directed edge used once). Region boundaries
// (edges between faces that are not coplanar or carry different patches) never move.
TriangleMesh canonical_mesh(const TriangleMesh& mesh);

}  // namespace plowshare::geometry
