#pragma once

#include "dem/Vec3.h"

namespace plowshare::dem {

// Load exerted by the particles on one wall during the last force evaluation.
struct WallLoad {
  Vec3 force_n;
  Vec3 torque_nm;  // about the wall's torque reference point, rolling torques included
  // The same torque from the contact forces alone, without the rolling-resistance torques:
  // what LIGGGHTS' mesh/surface/stress reports (mesh walls only).
  Vec3 force_torque_nm;
  unsigned contacts = 0;
};

// The normal parts of a mesh wall's load: the contact forces' components along their contact
// normals, and their torque about the same reference as WallLoad::torque_nm. The tangential parts
// are the rest: force_n - force_n here, force_torque_nm - torque_nm here.
struct NormalLoad {
  Vec3 force_n;
  Vec3 torque_nm;
};

}  // namespace plowshare::dem
