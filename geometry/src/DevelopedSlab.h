#pragma once
// A thin solid built over a planar outline: the outline's patches are meshed together in 2-D
// (constrained Delaunay, patch borders kept as edges), every 2-D vertex gives a front and a back
// point, and the border is closed by side strips. Front and back share one triangulation, so the
// solid is closed and 2-manifold by construction; no boolean operation is needed inside a slab.
#include <functional>
#include <string>
#include <vector>

#include "geometry/TriangleMesh.h"

namespace plowshare::geometry::detail {

struct Point2 {
  double u = 0.0;
  double v = 0.0;
};

struct SlabPatch {
  std::vector<Point2> outline;  // simple polygon, either orientation
  std::string front_label;
  Vec3 back_offset;  // developed offset from front to back for this patch's faces
  // How much longer the front surface is than the (u, v) plane along u and v (1 / cos of its
  // slope): the lattice is that much finer there, so that cells are about max_edge_m long on
  // the surface itself, not only in the plane. Steeply swept lobes need it.
  double u_stretch = 1.0;
  double v_stretch = 1.0;
};

struct SlabSpec {
  std::vector<SlabPatch> patches;  // must not overlap; classification is first-match
  double max_edge_m = 0.01;
  // Developed front point of 2-D point (u, v) on patch index p. Must be continuous across
  // patch borders.
  std::function<Vec3(double u, double v, std::size_t patch)> front;
  // Developed -> world map (a diffeomorphism on the slab's region).
  std::function<Vec3(const Vec3&)> to_world;
  std::string back_label = "back";
  std::string edge_label = "edge";
};

// Throws GeometryError when the outline cannot bound a solid (pinched or empty region).
TriangleMesh build_developed_slab(const SlabSpec& spec);

}  // namespace plowshare::geometry::detail
