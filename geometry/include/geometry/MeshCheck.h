#pragma once
// Validity of a mesh as a solid for CAD and for the engine: closed, 2-manifold, consistently
// and outward oriented, free of self-intersections and degenerate faces. Problems are listed
// with a location so that a user can find them in their CAD program.
#include <string>
#include <vector>

#include "geometry/TriangleMesh.h"

namespace plowshare::geometry {

struct MeshCheckReport {
  std::size_t border_edges = 0;        // edges with one face: holes
  std::size_t non_manifold_edges = 0;  // edges with three or more faces
  std::size_t non_manifold_vertices = 0;
  std::size_t inconsistent_edges = 0;  // two faces traversing an edge the same way
  std::size_t degenerate_faces = 0;    // repeated vertex, collinear or zero-area triangles
  std::size_t self_intersecting_pairs = 0;
  std::size_t connected_components = 0;
  std::size_t non_finite_vertices = 0;  // NaN or infinite coordinates: nothing else is checked
  bool self_intersections_checked = false;
  double signed_volume_m3 = 0.0;
  std::vector<std::string> problems;

  bool closed() const { return border_edges == 0; }
  bool two_manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
  bool consistently_oriented() const { return inconsistent_edges == 0; }
  bool outward_oriented() const { return consistently_oriented() && signed_volume_m3 > 0.0; }
  bool self_intersection_free() const {
    return self_intersections_checked && self_intersecting_pairs == 0;
  }
  bool valid_solid() const {
    return non_finite_vertices == 0 && closed() && two_manifold() && outward_oriented() &&
           self_intersection_free() && degenerate_faces == 0;
  }
};

// Every failed check adds a line to `problems`, so a mesh that is not a valid solid always has
// at least one.
MeshCheckReport check_mesh(const TriangleMesh& mesh);

}  // namespace plowshare::geometry
