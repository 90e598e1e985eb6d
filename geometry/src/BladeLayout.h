#pragma once
// The blade's layout in developed coordinates (a axial, b setback, h height; see
// PlowshareParameters.h): the outline of every patch, the front-surface function b = f(a, h)
// and the map to the shaft frame. It is the one place that turns parameters into shape.
#include "DevelopedSlab.h"
#include "geometry/PlowshareParameters.h"

namespace plowshare::geometry::detail {

class BladeLayout {
 public:
  explicit BladeLayout(const PlowshareParameters& p);

  SlabSpec blade_slab() const;
  SlabSpec bottom_slab() const;

  // Developed (a, b, h) -> shaft frame. The rod lies on +x; the tip leads it by rod_setback_m.
  Vec3 to_world(const Vec3& developed) const;
  double outer_radius_m() const { return r_out_; }
  // Setback of the rod axis behind the tip, chosen so that the rod's leading edge ends inside
  // the slab behind the ridge.
  double rod_setback_m() const { return rod_setback_; }

 private:
  double wing_end_a(double h) const;         // axial end of a wing at height h (a > 0 side)
  double v_surface_b(double a, double h) const;  // front setback of the V (wings, nose, rear)
  double lobe_surface_b(double a, double h) const;  // front setback of a lobe (a > 0 side)

  PlowshareParameters p_;
  double r_out_;
  double tan_sweep_, cos_sweep_, tan_tilt_, tan_lobe_;
  double half_nose_, wing_bottom_, wing_top_;
  double wing_offset_;  // setback offset front -> back giving the wing's normal thickness
  double rod_setback_;
};

}  // namespace plowshare::geometry::detail
