#pragma once
// Closed meshes built here are consistently oriented by construction; this flips them as a
// whole when the construction's handedness made them inward (negative signed volume).
#include "geometry/TriangleMesh.h"

namespace plowshare::geometry::detail {

double signed_volume(const TriangleMesh& mesh);
void orient_outward(TriangleMesh& mesh);

}  // namespace plowshare::geometry::detail
