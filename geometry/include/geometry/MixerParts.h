#pragma once
// The other parts of a plough mixer (the paper's Fig. 16): scrapers at the drum ends, the
// chopper, the hopper, and the whole mixer laid out around one shaft. The paper gives the
// drum (radius 0.25 m, length 0.78 m), two plowshares 180 deg apart, two scrapers at the sides
// and a chopper in the middle, but no part dimensions: the defaults below are ours and are
// documented as such (docs/geometry.md). Every part is a closed, labelled solid in the shaft
// frame (axis +y, motion = positive rotation about +y).
#include <string>
#include <vector>

#include "geometry/PlowshareParameters.h"
#include "geometry/TriangleMesh.h"

namespace plowshare::geometry {

// A blade sweeping the drum wall next to an end plate, turned so that the end next to the
// plate leads: it pushes the powder it meets away from the plate, towards the middle; on an
// arm to the shaft.
struct ScraperParameters {
  double drum_radius_m = 0.25;
  double clearance_m = 0.008;      // to the drum wall
  double end_clearance_m = 0.008;  // to the end plate
  double width_m = 0.10;           // axial extent of the blade before turning
  double height_m = 0.07;          // radial height
  double angle_deg = 30.0;         // turn from the axial direction at the wall; plate side leads
  double thickness_m = 0.006;
  double arm_width_m = 0.025;      // square arm
  double mounting_radius_m = 0.03;
  double mesh_size_m = 0.008;
};
// at_min_end: next to the end plate at y = 0 (pushes towards +y); else next to y = length.
// The blade's plate-side end sits end_clearance_m from the plate. Arm along +x at angle 0.
TriangleMesh build_scraper(const ScraperParameters& p, double drum_length_m, bool at_min_end);

// A chopper: a hub on its own axis with stacked crossed blades. Built with its axis along +x
// (entering the drum through the side wall), centred at the origin.
struct ChopperParameters {
  double hub_radius_m = 0.015;
  double hub_length_m = 0.10;
  int blades_per_stack = 2;        // crossed blades: 2 makes a cross of 4 arms
  int stacks = 3;
  double blade_radius_m = 0.06;    // tip distance from the chopper axis
  double blade_width_m = 0.02;
  double blade_thickness_m = 0.004;
  double mesh_size_m = 0.008;
};
TriangleMesh build_chopper(const ChopperParameters& p);

// A funnel above the drum: a thick-walled truncated cone, axis +z, wide end up.
struct HopperParameters {
  double top_radius_m = 0.20;
  double bottom_radius_m = 0.08;
  double height_m = 0.30;
  double wall_thickness_m = 0.005;
  int segments = 96;
};
TriangleMesh build_hopper(const HopperParameters& p);

struct MixerPart {
  std::string name;  // "drum", "shaft", "plowshare_1", "scraper_min", "chopper", "hopper", ...
  TriangleMesh mesh;
  bool rotates_with_shaft = false;
};

struct MixerLayout {
  double drum_radius_m = 0.25;
  double drum_length_m = 0.78;
  double shaft_radius_m = 0.03;
  PlowshareParameters plowshare;    // drum_radius_m is taken from the layout
  std::vector<double> plowshare_axial_positions_m = {0.20, 0.58};
  std::vector<double> plowshare_angles_deg = {0.0, 180.0};
  ScraperParameters scraper;
  std::vector<double> scraper_angles_deg = {90.0, 270.0};
  ChopperParameters chopper;
  double chopper_axial_position_m = 0.39;  // in the middle
  double chopper_entry_angle_deg = 0.0;     // through the side wall at +x, axis horizontal
  HopperParameters hopper;
  double hopper_axial_position_m = 0.39;
};

// Every part placed in the shaft frame; throws GeometryError when a part cannot be built or
// two rotating parts would collide.
std::vector<MixerPart> build_mixer(const MixerLayout& layout);

}  // namespace plowshare::geometry
