#pragma once

#include "dem/Result.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

// A closed region for insertion: an axis-aligned box or a finite cylinder.
struct Region {
  enum class Shape { box, cylinder };
  Shape shape = Shape::box;
  Vec3 min_m;
  Vec3 max_m;
  Vec3 axis_start_m;
  Vec3 axis_direction{0.0, 0.0, 1.0};
  double radius_m = 0.0;
  double length_m = 0.0;

  // True when a sphere of radius `margin_m` centred at p lies inside.
  bool contains(const Vec3& p, double margin_m = 0.0) const;
  void bounds(Vec3& lo, Vec3& hi) const;
  double volume_m3() const;
  ErrorText validate() const;
};

}  // namespace plowshare::dem
