#pragma once
// A sphere touching a triangle mesh across a shared edge or vertex must get one contact, not
// two or three. A contact is real where the distance from the sphere centre to the mesh has a
// local minimum: always at a face's interior point; at an edge or vertex point only when every
// face around that edge or vertex has the same point as its own closest point (otherwise a
// neighbouring face comes closer and the point is not a minimum). Contacts at the same point
// (a shared edge or vertex seen from each of its faces) are kept once. Sliding over a finely
// or coarsely meshed plane then gives the same single contact as an analytic plane.
#include <cstdint>
#include <span>

#include "dem/TriangleMeshTopology.h"
#include "dem/TrianglePoint.h"

namespace plowshare::dem {

struct MeshContactCandidate {
  std::uint32_t triangle = 0;
  TriangleFeature feature = TriangleFeature::face;
  Vec3 point;               // closest point on the triangle
  double distance_m = 0.0;  // sphere centre to point
};

// `candidates` must hold every triangle whose closest point lies within the sphere. Compacts
// the kept contacts to the front and returns their number; points closer than
// merge_distance_m count as the same point (rounding on shared edges). No allocation.
std::size_t filter_mesh_contacts(const TriangleMeshTopology& topology,
                                 std::span<MeshContactCandidate> candidates,
                                 double merge_distance_m);

}  // namespace plowshare::dem
