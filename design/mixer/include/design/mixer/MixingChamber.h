#pragma once
// The mixing chamber of a horizontal-shaft mixer: the drum's cylinder. Grains outside it (in
// the hopper, in its neck) belong to the batch but not to the chamber.
#include "dem/Vec3.h"

namespace plowshare::design::mixer {

struct MixingChamber {
  dem::Vec3 axis_start_m;
  dem::Vec3 axis_direction{0.0, 1.0, 0.0};  // need not be of unit length
  double radius_m = 0.25;
  double length_m = 0.78;

  // Whether a grain centred at `x` lies inside the cylinder (its surface included).
  bool contains(const dem::Vec3& x) const;
  // The axis-aligned box around the cylinder.
  void bounds(dem::Vec3& lo, dem::Vec3& hi) const;
};

}  // namespace plowshare::design::mixer
