#include <string>

#include "geometry/GeometryError.h"
#include "geometry/PlowshareParameters.h"

namespace plowshare::geometry {
namespace {

// The paper (section 4.1, Fig. 11) gives the designs in words and pictures, not dimensions.
// The dimensions below are ours, chosen so that each preset's working-surface area and axial
// width come within 2% of the values implied by Table 3 (Moment / (Moment/Area) and
// Moment / (Moment/Width)): original 0.01748 m2 / 0.2534 m, Variant 1 0.02247 m2 / 0.277 m,
// Variant 2 0.02475 m2 / 0.2535 m. tests/geometry/PlowsharePresetTest.cpp holds them to it.
PlowshareParameters original() {
  PlowshareParameters p;
  p.blade_width_m = 0.3049;
  p.blade_height_m = 0.0706;
  p.top_width_ratio = 0.5;
  p.sweep_angle_deg = 35.0;
  p.tilt_deg = 30.0;
  p.nose_width_m = 0.020;
  p.rear_extension_m = 0.012;
  p.rear_width_ratio = 0.4389;  // 0.060 m
  p.rod_profile = RodProfile::rectangular;
  p.rod_chord_m = 0.030;
  p.rod_thickness_m = 0.015;
  p.rod_length_m = 0.175;
  p.bottom_surface = true;
  return p;
}

// Variant 1: outward trailing lobes and the aerodynamic rod.
PlowshareParameters variant1() {
  PlowshareParameters p = original();
  p.lobe_height_m = 0.0472;
  p.lobe_axial_spread_m = 0.0118;
  p.lobe_sweep_deg = 80.0;
  p.lobe_reach_m = 0.005;
  p.lobe_direction = LobeDirection::outward;
  p.rod_profile = RodProfile::naca;
  p.rod_chord_m = 0.050;
  p.rod_thickness_m = 0.015;
  return p;
}

// Variant 2 "maintains the terminal lobes introduced in variant 1, although they extend more
// inward and less outward, and the inclined surface of the plowshare is prolonged behind the
// shaft": Variant 1's lobes, the same size, at the inner side of the wing ends with no radial
// reach; the rear surface at the original's width, 22 mm high instead of 12 mm; no bottom
// cylindrical surface. An earlier reading (lobes shrunk to 14.4 mm x 6 mm reaching 20 mm
// inward, a 45 mm x 100 mm rear surface: the same area and width) left the lobes almost
// unloaded and Variant 2 with 2-5 % more sideways push than the original (the paper: 18 %);
// docs/measurements.md, "which Variant 2".
PlowshareParameters variant2() {
  PlowshareParameters p = variant1();
  p.blade_width_m = 0.3050;
  p.lobe_reach_m = 0.0;
  p.lobe_direction = LobeDirection::inward;
  p.rear_extension_m = 0.022;
  p.bottom_surface = false;
  return p;
}

}  // namespace

PlowshareParameters preset_parameters(const std::string& name) {
  if (name == "original") return original();
  if (name == "variant1") return variant1();
  if (name == "variant2") return variant2();
  throw GeometryError("unknown plowshare preset '" + name +
                      "'; expected one of: original, variant1, variant2");
}

const char* const* preset_names() {
  static const char* const names[] = {"original", "variant1", "variant2", nullptr};
  return names;
}

std::string to_string(LobeDirection d) {
  return d == LobeDirection::outward ? "outward" : "inward";
}

std::string to_string(RodProfile p) { return p == RodProfile::rectangular ? "rectangular" : "naca"; }

}  // namespace plowshare::geometry
