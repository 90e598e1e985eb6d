#pragma once

#include <cstdint>
#include <vector>

#include "dem/Vec3.h"
#include "dem/WallSettings.h"

namespace plowshare::dem {

// Pair types of the contact loop. Meshes (issue 4) add sphere_triangle here and one branch in
// the face dispatch; particles and walls meet only through this table.
enum class FaceKind : std::uint8_t { plane, cylinder_inner };

// One analytic surface of a wall, in the wall's rest frame.
struct WallFace {
  FaceKind kind = FaceKind::plane;
  std::uint32_t wall = 0;
  Vec3 point_m;     // plane point, or cylinder axis start
  Vec3 direction;   // plane inward normal, or cylinder axis
  double radius_m = 0.0;  // cylinder radius; for caps, the disc radius (0: unbounded plane)
  double length_m = 0.0;  // cylinder length
  Vec3 axis_point_m;      // caps: the cylinder axis start, to bound the disc
  Vec3 axis_direction;
};

// Signed distance from the wall surface to a point (positive on the particle side) and the unit
// normal from the point towards the surface. Returns false when the point is outside the face's
// reach (beyond a cylinder end, off a cap disc).
struct FaceDistance {
  double distance_m = 0.0;
  Vec3 toward_wall;
};
bool face_distance(const WallFace& face, const Vec3& p, FaceDistance& out);

// Conservative test used at neighbour rebuilds: false only when no point within `reach` of p
// can touch the face (disc and length bounds ignored).
bool face_within_reach(const WallFace& face, const Vec3& p, double reach);

std::vector<WallFace> make_faces(const WallSettings& wall, std::uint32_t wall_index);

}  // namespace plowshare::dem
