#include "BladeLayout.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "DrumWallMap.h"

namespace plowshare::geometry::detail {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// The bottom plate floats this far inside the outer edge so that it crosses the wing plates
// instead of sharing the outer edge's surface (shared surfaces make boolean unions fragile).
constexpr double kBottomInset = 0.0005;

// Offset along the setback direction that gives normal thickness t to a plane b = f(a, h)
// with slopes df/da and df/dh.
double setback_offset(double t, double slope_a, double slope_h) {
  return t * std::sqrt(1.0 + slope_a * slope_a + slope_h * slope_h);
}
}  // namespace

BladeLayout::BladeLayout(const PlowshareParameters& p) : p_(p) {
  r_out_ = p.drum_radius_m - p.clearance_m;
  tan_sweep_ = std::tan(p.sweep_angle_deg * kDeg);
  cos_sweep_ = std::cos(p.sweep_angle_deg * kDeg);
  tan_tilt_ = std::tan(p.tilt_deg * kDeg);
  tan_lobe_ = std::tan(p.lobe_sweep_deg * kDeg);
  half_nose_ = 0.5 * p.nose_width_m;
  wing_bottom_ = 0.5 * (p.blade_width_m - p.nose_width_m);
  wing_top_ = wing_bottom_ * p.top_width_ratio;
  wing_offset_ = setback_offset(p.blade_thickness_m, tan_sweep_, tan_tilt_);

  const double rod_end_radius = p.mounting_radius_m + p.rod_length_m;
  const double rod_end_height = r_out_ - rod_end_radius;
  const double half_rod = 0.5 * p.rod_thickness_m;
  const double front_at_rod_end =
      std::max(0.0, half_rod - half_nose_) * tan_sweep_ + rod_end_height * tan_tilt_;
  const double leading_edge_ahead = r_out_ * std::atan(0.5 * p.rod_chord_m / rod_end_radius);
  rod_setback_ = front_at_rod_end + leading_edge_ahead + 0.5 * wing_offset_;
}

double BladeLayout::wing_end_a(double h) const {
  const double length = wing_bottom_ + (wing_top_ - wing_bottom_) * h / p_.blade_height_m;
  return half_nose_ + length * cos_sweep_;
}

double BladeLayout::v_surface_b(double a, double h) const {
  return std::max(0.0, std::abs(a) - half_nose_) * tan_sweep_ + h * tan_tilt_;
}

double BladeLayout::lobe_surface_b(double a, double h) const {
  // The plane through the wing's trailing edge that recedes at the lobe's sweep per unit of
  // axial distance: continuous with the wing along the edge.
  return v_surface_b(wing_end_a(h), h) + (std::abs(a) - wing_end_a(h)) * tan_lobe_;
}

Vec3 BladeLayout::to_world(const Vec3& d) const {
  // The tip leads the rod (on +x) by the rod's setback.
  return DrumWallMap{r_out_, rod_setback_ / r_out_}.to_world(d);
}

SlabSpec BladeLayout::blade_slab() const {
  SlabSpec spec;
  spec.max_edge_m = p_.mesh_size_m;
  const double H = p_.blade_height_m;
  const double aH = wing_end_a(H);
  const Vec3 wing_back{0.0, wing_offset_, 0.0};

  // Lobes first: their outline is the only one that may leave the wings' region. The lobe
  // root points are also vertices of the wing outline, so the shared border is one edge.
  const bool lobes = p_.lobe_height_m > 0.0;
  const double lobe_dir = p_.lobe_direction == LobeDirection::outward ? -1.0 : 1.0;
  std::vector<double> wing_end_heights = {0.0, H};
  if (lobes) {
    const double h0 = p_.lobe_direction == LobeDirection::outward ? 0.0 : H - p_.lobe_height_m;
    const double h1 = h0 + p_.lobe_height_m;
    wing_end_heights = {0.0, h0, h1, H};
    const double dh = 1e-3;
    const double lobe_slope_h = (lobe_surface_b(aH + 1.0, dh) - lobe_surface_b(aH + 1.0, 0.0)) / dh;
    const double s = p_.lobe_axial_spread_m;
    const double reach = lobe_dir * p_.lobe_reach_m;
    const Vec3 lobe_back{0.0, setback_offset(p_.blade_thickness_m, tan_lobe_, lobe_slope_h), 0.0};
    const double lobe_u_stretch = std::sqrt(1.0 + tan_lobe_ * tan_lobe_);
    const double lobe_v_stretch = std::sqrt(1.0 + lobe_slope_h * lobe_slope_h);
    for (double side : {-1.0, 1.0}) {
      SlabPatch lobe;
      lobe.front_label = side < 0 ? "lobe_left" : "lobe_right";
      lobe.back_offset = lobe_back;
      lobe.u_stretch = lobe_u_stretch;
      lobe.v_stretch = lobe_v_stretch;
      lobe.outline = {{side * wing_end_a(h0), h0},
                      {side * (wing_end_a(h0) + s), h0 + reach},
                      {side * (wing_end_a(h1) + s), h1 + reach},
                      {side * wing_end_a(h1), h1}};
      spec.patches.push_back(lobe);
    }
  }
  for (double side : {-1.0, 1.0}) {
    SlabPatch wing;
    wing.front_label = side < 0 ? "left_face" : "right_face";
    wing.back_offset = wing_back;
    wing.u_stretch = std::sqrt(1.0 + tan_sweep_ * tan_sweep_);
    wing.v_stretch = std::sqrt(1.0 + tan_tilt_ * tan_tilt_);
    wing.outline = {{side * half_nose_, 0.0}};
    for (double h : wing_end_heights) {
      const Point2 q{side * wing_end_a(h), h};
      if (wing.outline.back().u != q.u || wing.outline.back().v != q.v) wing.outline.push_back(q);
    }
    wing.outline.push_back({side * half_nose_, H});
    spec.patches.push_back(wing);
  }
  if (half_nose_ > 0.0) {
    SlabPatch nose;
    nose.front_label = "nose";
    nose.back_offset = {0.0, setback_offset(p_.blade_thickness_m, 0.0, tan_tilt_), 0.0};
    nose.v_stretch = std::sqrt(1.0 + tan_tilt_ * tan_tilt_);
    nose.outline = {{-half_nose_, 0.0}, {half_nose_, 0.0}, {half_nose_, H}, {-half_nose_, H}};
    spec.patches.push_back(nose);
  }
  if (p_.rear_extension_m > 0.0) {
    SlabPatch rear;
    rear.front_label = "rear_surface";
    rear.back_offset = wing_back;
    rear.u_stretch = std::sqrt(1.0 + tan_sweep_ * tan_sweep_);
    rear.v_stretch = std::sqrt(1.0 + tan_tilt_ * tan_tilt_);
    const double w = p_.rear_width_ratio * aH;
    const double top = H + p_.rear_extension_m;
    rear.outline = {{-w, H}, {w, H}, {w, top}, {-w, top}};
    spec.patches.push_back(rear);
  }
  const std::size_t lobe_patches = lobes ? 2 : 0;
  spec.front = [this, lobe_patches](double a, double h, std::size_t patch) {
    const double b = patch < lobe_patches ? lobe_surface_b(a, h) : v_surface_b(a, h);
    return Vec3{a, b, h};
  };
  spec.to_world = [this](const Vec3& d) { return to_world(d); };
  return spec;
}

SlabSpec BladeLayout::bottom_slab() const {
  // A curved plate under the V: outline in (a, b), thickness along h. Its slanted sides sit
  // inside the wing plates over the plate's whole height, so the union joins them.
  const double t_bottom = 0.5 * p_.blade_thickness_m;
  const double top = kBottomInset + t_bottom;
  const double side_b = kBottomInset * tan_tilt_ + 0.5 * (t_bottom * tan_tilt_ + wing_offset_);
  const double a_end = wing_end_a(top) - 0.001;
  const double b_end = (a_end - half_nose_) * tan_sweep_ + side_b;
  SlabSpec spec;
  spec.max_edge_m = p_.mesh_size_m;
  SlabPatch plate;
  plate.front_label = "bottom";
  plate.back_offset = {0.0, 0.0, t_bottom};
  if (half_nose_ > 0.0) {
    plate.outline = {{-half_nose_, side_b}, {half_nose_, side_b}, {a_end, b_end}, {-a_end, b_end}};
  } else {
    plate.outline = {{0.0, side_b}, {a_end, b_end}, {-a_end, b_end}};
  }
  spec.patches.push_back(plate);
  spec.front = [](double a, double b, std::size_t) { return Vec3{a, b, kBottomInset}; };
  spec.to_world = [this](const Vec3& d) { return to_world(d); };
  spec.back_label = "bottom";
  spec.edge_label = "bottom";
  return spec;
}

}  // namespace plowshare::geometry::detail
