#pragma once

#include "dem/Vec3.h"

namespace plowshare::dem {

// Load exerted by the particles on one wall during the last force evaluation.
struct WallLoad {
  Vec3 force_n;
  Vec3 torque_nm;  // about the wall's torque reference point, rolling torques included
  unsigned contacts = 0;
};

}  // namespace plowshare::dem
