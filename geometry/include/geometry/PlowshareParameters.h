#pragma once
// The parametric plowshare family: every design between and beyond the paper's original,
// Variant 1 and Variant 2. Every field is SI, its unit in its name; ranges live in the
// parameter table (PlowshareParameterTable.h) so that the command line, the study files and
// the docs share one definition.
//
// Frame (the shaft frame, see ShaftFrame.h): shaft axis +y, the plowshare's support rod along
// +x at placement angle 0, direction of motion -z (positive rotation about +y).
// "Developed" coordinates of the blade: a = axial offset from the blade centre, b = setback
// behind the leading tip measured as arc length on the outer-edge circle, h = height above the
// outer edge measured radially inwards. The outer edge (h = 0) follows the drum wall at
// clearance_m everywhere.
#include <string>

namespace plowshare::geometry {

enum class LobeDirection { outward, inward };
enum class RodProfile { rectangular, naca };

struct PlowshareParameters {
  // Cell the blade is built for.
  double drum_radius_m = 0.25;
  double clearance_m = 0.010;  // radial gap between the blade's outer edge and the drum wall

  // The V-shaped blade: two wing plates meeting at a leading ridge (or a flat nose).
  double blade_width_m = 0.30;      // developed width: along the outer edges, wing tip to wing tip
  double blade_height_m = 0.07;     // radial height of the wings
  double top_width_ratio = 0.5;     // developed top-edge length / bottom-edge length of a wing
  double sweep_angle_deg = 35.0;    // angle of each wing's outer edge from the axial direction
  double tilt_deg = 30.0;           // backward lean of the working faces from the radial plane
  double blade_thickness_m = 0.006; // normal thickness of the wing plates
  double nose_width_m = 0.0;        // ridge/tip shape: 0 = sharp ridge, > 0 = flat nose strip

  // Trailing lobes at each wing's trailing end (lobe_height_m = 0: no lobes).
  double lobe_height_m = 0.0;        // radial height of the lobe's root on the wing end
  double lobe_axial_spread_m = 0.0;  // how far the lobe reaches axially beyond the wing end
  double lobe_sweep_deg = 70.0;      // sweep of the lobe surface (>= sweep: it trails behind)
  double lobe_reach_m = 0.0;         // radial shift of the lobe's tip edge, in lobe_direction
  LobeDirection lobe_direction = LobeDirection::outward;

  // Rear inclined surface: the V continued above the wings, behind the support rod.
  double rear_extension_m = 0.0;  // radial height of the rear surface above the wings
  double rear_width_ratio = 0.5;  // its axial width over the wings' top axial width

  // Support rod (arm) joining the blade to the shaft, radial, behind the ridge.
  RodProfile rod_profile = RodProfile::rectangular;
  double rod_chord_m = 0.030;      // size along the direction of motion
  double rod_thickness_m = 0.015;  // size along the axis (NACA: the maximum thickness)
  double mounting_radius_m = 0.030; // radius where the rod leaves the shaft (the shaft radius)
  double rod_length_m = 0.160;      // radial length from the mounting radius to the rod's end

  // Bottom cylindrical surface: a curved plate at the outer edge, behind the wings.
  bool bottom_surface = true;

  // Target edge length of the surface triangulation.
  double mesh_size_m = 0.008;
};

// The three designs of section 4.1 of the paper; throws GeometryError for an unknown name.
PlowshareParameters preset_parameters(const std::string& preset_name);
const char* const* preset_names();  // null-terminated list: original, variant1, variant2

std::string to_string(LobeDirection d);
std::string to_string(RodProfile p);

}  // namespace plowshare::geometry
