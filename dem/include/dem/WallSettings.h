#pragma once

#include <array>
#include <optional>
#include <string>

#include "dem/Result.h"
#include "dem/RotationProfile.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

enum class WallShape { plane, box, cylinder };

// An analytic wall with its own material and optional prescribed rotation. Coordinates are
// those of the wall at rest (angle 0).
struct WallSettings {
  std::string name;
  WallShape shape = WallShape::plane;
  unsigned material = 0;

  // plane: particles live on the side the normal points to
  Vec3 point_m;
  Vec3 normal{0.0, 0.0, 1.0};

  // box: particles live inside; faces ordered x-, x+, y-, y+, z-, z+
  Vec3 min_m;
  Vec3 max_m;
  std::array<bool, 6> open_faces{};

  // cylinder: particles live inside; axis from axis_start_m along axis_direction
  Vec3 axis_start_m;
  Vec3 axis_direction{0.0, 0.0, 1.0};
  double radius_m = 0.0;
  double length_m = 0.0;
  bool cap_start = true;
  bool cap_end = true;

  std::optional<RotationProfile> rotation;
  // Torque on the wall is reported about this point (the rotation origin when rotating).
  Vec3 torque_reference_m;

  ErrorText validate() const;
};

}  // namespace plowshare::dem
