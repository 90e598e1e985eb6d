#include "geometry/PlowshareParameterTable.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

#include "geometry/GeometryError.h"

namespace plowshare::geometry {
namespace {

struct Binding {
  double PlowshareParameters::*number = nullptr;
  bool PlowshareParameters::*boolean = nullptr;
  // Choices are enums: read and written through their index in ParameterSpec::choices.
  int (*get_choice)(const PlowshareParameters&) = nullptr;
  void (*set_choice)(PlowshareParameters&, int) = nullptr;
};

struct Entry {
  ParameterSpec spec;
  Binding binding;
};

Entry number(const char* name, const char* unit, double lo, double hi,
             double PlowshareParameters::*field, const char* description) {
  return {{name, ParameterKind::number, unit, lo, hi, {}, description}, {field}};
}

const std::vector<Entry>& entries() {
  using P = PlowshareParameters;
  static const std::vector<Entry> table = [] {
    std::vector<Entry> t;
    t.push_back(number("drum_radius_m", "m", 0.05, 2.0, &P::drum_radius_m,
                       "inner radius of the drum the blade is built for"));
    t.push_back(number("clearance_m", "m", 0.001, 0.05, &P::clearance_m,
                       "radial gap between the blade's outer edge and the drum wall"));
    t.push_back(number("blade_width_m", "m", 0.02, 1.5, &P::blade_width_m,
                       "developed blade width, along the outer edges from wing tip to wing tip "
                       "(nose included); the axial width is smaller by the sweep"));
    t.push_back(number("blade_height_m", "m", 0.01, 0.5, &P::blade_height_m,
                       "radial height of the wings above the outer edge"));
    t.push_back(number("top_width_ratio", "1", 0.05, 1.0, &P::top_width_ratio,
                       "developed length of a wing's top edge over its bottom edge"));
    t.push_back(number("sweep_angle_deg", "deg", 0.0, 75.0, &P::sweep_angle_deg,
                       "angle of each wing's outer edge from the axial direction"));
    t.push_back(number("tilt_deg", "deg", 0.0, 60.0, &P::tilt_deg,
                       "backward lean of the working faces from the radial plane"));
    t.push_back(number("blade_thickness_m", "m", 0.001, 0.05, &P::blade_thickness_m,
                       "normal thickness of the wing plates"));
    t.push_back(number("nose_width_m", "m", 0.0, 0.3, &P::nose_width_m,
                       "axial width of the flat nose between the wings (0: sharp ridge)"));
    t.push_back(number("lobe_height_m", "m", 0.0, 0.5, &P::lobe_height_m,
                       "radial height of each trailing lobe's root on the wing end (0: no lobes)"));
    t.push_back(number("lobe_axial_spread_m", "m", 0.0, 0.3, &P::lobe_axial_spread_m,
                       "axial reach of each lobe beyond the wing end"));
    t.push_back(number("lobe_sweep_deg", "deg", 0.0, 80.0, &P::lobe_sweep_deg,
                       "sweep angle of the lobe surface; at least sweep_angle_deg (it trails)"));
    t.push_back(number("lobe_reach_m", "m", 0.0, 0.3, &P::lobe_reach_m,
                       "radial shift of the lobe's tip edge in lobe_direction"));
    t.push_back({{"lobe_direction", ParameterKind::choice, "", 0, 0, {"outward", "inward"},
                  "outward: lobes at the outer (wall) side of the wing end, reaching towards "
                  "the wall; inward: at the inner side, reaching towards the shaft"},
                 {nullptr, nullptr,
                  [](const P& p) { return p.lobe_direction == LobeDirection::outward ? 0 : 1; },
                  [](P& p, int i) {
                    p.lobe_direction = i == 0 ? LobeDirection::outward : LobeDirection::inward;
                  }}});
    t.push_back(number("rear_extension_m", "m", 0.0, 0.4, &P::rear_extension_m,
                       "radial height of the rear inclined surface above the wings"));
    t.push_back(number("rear_width_ratio", "1", 0.05, 1.0, &P::rear_width_ratio,
                       "axial width of the rear inclined surface over the wings' top axial "
                       "width (a ratio, so that sweep families keep it within the wings)"));
    t.push_back({{"rod_profile", ParameterKind::choice, "", 0, 0, {"rectangular", "naca"},
                  "support rod cross-section: rectangular or symmetric NACA 4-digit airfoil"},
                 {nullptr, nullptr,
                  [](const P& p) { return p.rod_profile == RodProfile::rectangular ? 0 : 1; },
                  [](P& p, int i) {
                    p.rod_profile = i == 0 ? RodProfile::rectangular : RodProfile::naca;
                  }}});
    t.push_back(number("rod_chord_m", "m", 0.005, 0.2, &P::rod_chord_m,
                       "rod size along the direction of motion"));
    t.push_back(number("rod_thickness_m", "m", 0.002, 0.1, &P::rod_thickness_m,
                       "rod size along the axis (NACA: maximum thickness)"));
    t.push_back(number("mounting_radius_m", "m", 0.005, 1.0, &P::mounting_radius_m,
                       "radius at which the rod leaves the shaft"));
    t.push_back(number("rod_length_m", "m", 0.01, 2.0, &P::rod_length_m,
                       "radial length of the rod from the mounting radius to its outer end"));
    t.push_back({{"bottom_surface", ParameterKind::boolean, "", 0, 0, {},
                  "curved plate at the outer edge behind the wings, following the drum wall"},
                 {nullptr, &P::bottom_surface}});
    t.push_back(number("mesh_size_m", "m", 0.001, 0.05, &P::mesh_size_m,
                       "target edge length of the surface triangulation"));
    return t;
  }();
  return table;
}

const Entry& find_entry(const std::string& name) {
  for (const auto& e : entries()) {
    if (e.spec.name == name) return e;
  }
  std::ostringstream msg;
  msg << "unknown plowshare parameter '" << name << "'; known parameters:";
  for (const auto& e : entries()) msg << ' ' << e.spec.name;
  throw GeometryError(msg.str());
}

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string range_text(const ParameterSpec& s) {
  return "[" + format_number(s.min_value) + ", " + format_number(s.max_value) + "] " + s.unit;
}

[[noreturn]] void refuse(const std::string& name, double value, const std::string& why) {
  throw GeometryError("plowshare parameter " + name + " = " + format_number(value) + ": " + why);
}

}  // namespace

const std::vector<ParameterSpec>& plowshare_parameter_specs() {
  static const std::vector<ParameterSpec> specs = [] {
    std::vector<ParameterSpec> s;
    for (const auto& e : entries()) s.push_back(e.spec);
    return s;
  }();
  return specs;
}

void set_plowshare_parameter(PlowshareParameters& p, const std::string& name,
                             const std::string& text) {
  const Entry& e = find_entry(name);
  switch (e.spec.kind) {
    case ParameterKind::number: {
      double v = 0.0;
      const char* first = text.data();
      const char* last = text.data() + text.size();
      auto [ptr, ec] = std::from_chars(first, last, v);
      if (ec != std::errc() || ptr != last || !std::isfinite(v)) {
        throw GeometryError("plowshare parameter " + name + ": '" + text +
                            "' is not a number; expected a value in " + range_text(e.spec));
      }
      if (v < e.spec.min_value || v > e.spec.max_value) {
        refuse(name, v, "outside the allowed range " + range_text(e.spec));
      }
      p.*(e.binding.number) = v;
      return;
    }
    case ParameterKind::boolean: {
      if (text == "true" || text == "1" || text == "on") {
        p.*(e.binding.boolean) = true;
      } else if (text == "false" || text == "0" || text == "off") {
        p.*(e.binding.boolean) = false;
      } else {
        throw GeometryError("plowshare parameter " + name + ": '" + text +
                            "' is not a boolean; expected true or false");
      }
      return;
    }
    case ParameterKind::choice: {
      for (std::size_t i = 0; i < e.spec.choices.size(); ++i) {
        if (e.spec.choices[i] == text) {
          e.binding.set_choice(p, static_cast<int>(i));
          return;
        }
      }
      std::string allowed;
      for (const auto& c : e.spec.choices) allowed += (allowed.empty() ? "" : " | ") + c;
      throw GeometryError("plowshare parameter " + name + ": '" + text + "' is not one of " +
                          allowed);
    }
  }
}

void apply_plowshare_assignment(PlowshareParameters& p, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw GeometryError("parameter assignment '" + assignment + "': expected name=value");
  }
  set_plowshare_parameter(p, assignment.substr(0, eq), assignment.substr(eq + 1));
}

std::string plowshare_parameter_value(const PlowshareParameters& p, const std::string& name) {
  const Entry& e = find_entry(name);
  switch (e.spec.kind) {
    case ParameterKind::number:
      return format_number(p.*(e.binding.number));
    case ParameterKind::boolean:
      return p.*(e.binding.boolean) ? "true" : "false";
    case ParameterKind::choice:
      return e.spec.choices.at(static_cast<std::size_t>(e.binding.get_choice(p)));
  }
  return {};
}

double plowshare_parameter_number(const PlowshareParameters& p, const std::string& name) {
  const Entry& e = find_entry(name);
  if (e.spec.kind != ParameterKind::number) {
    throw GeometryError("plowshare parameter " + name + " is not numeric");
  }
  return p.*(e.binding.number);
}

void validate_plowshare_parameters(const PlowshareParameters& p) {
  for (const auto& e : entries()) {
    if (e.spec.kind != ParameterKind::number) continue;
    const double v = p.*(e.binding.number);
    if (!std::isfinite(v) || v < e.spec.min_value || v > e.spec.max_value) {
      refuse(e.spec.name, v, "outside the allowed range " + range_text(e.spec));
    }
  }
  const double deg = std::numbers::pi / 180.0;
  const double r_out = p.drum_radius_m - p.clearance_m;
  const double wing_length = 0.5 * (p.blade_width_m - p.nose_width_m);
  if (wing_length <= p.mesh_size_m) {
    refuse("blade_width_m", p.blade_width_m,
           "leaves wings shorter than one mesh cell; must exceed nose_width_m + 2 mesh_size_m = " +
               format_number(p.nose_width_m + 2 * p.mesh_size_m) + " m");
  }
  if (p.clearance_m >= 0.5 * p.drum_radius_m) {
    refuse("clearance_m", p.clearance_m, "must be below half the drum radius");
  }
  const bool lobes = p.lobe_height_m > 0.0;
  if (lobes) {
    if (p.lobe_height_m > p.blade_height_m) {
      refuse("lobe_height_m", p.lobe_height_m,
             "the lobe root cannot be taller than the wing end; at most blade_height_m = " +
                 format_number(p.blade_height_m) + " m");
    }
    if (p.lobe_sweep_deg < p.sweep_angle_deg) {
      refuse("lobe_sweep_deg", p.lobe_sweep_deg,
             "a trailing lobe sweeps back at least as much as the wing; must be >= "
             "sweep_angle_deg = " + format_number(p.sweep_angle_deg) + " deg");
    }
    const double min_spread = std::max(0.002, 0.25 * p.mesh_size_m);
    if (p.lobe_axial_spread_m < min_spread) {
      refuse("lobe_axial_spread_m", p.lobe_axial_spread_m,
             "a lobe must reach axially beyond the wing end by at least " +
                 format_number(min_spread) + " m (lobes are built over the axial direction)");
    }
    if (p.lobe_direction == LobeDirection::outward && p.lobe_reach_m > p.clearance_m - 0.001) {
      refuse("lobe_reach_m", p.lobe_reach_m,
             "an outward lobe reaching this far would cut the drum wall; with clearance_m = " +
                 format_number(p.clearance_m) + " m it must be at most " +
                 format_number(p.clearance_m - 0.001) + " m (1 mm gap kept)");
    }
    // A tapered wing's trailing edge leans inwards; an outward lobe is pushed out along
    // (spread, -reach) and must leave that edge outwards, or it folds back over the wing.
    const double taper = wing_length * (1.0 - p.top_width_ratio) *
                         std::cos(p.sweep_angle_deg * deg) / p.blade_height_m;
    if (p.lobe_direction == LobeDirection::outward &&
        p.lobe_axial_spread_m <= p.lobe_reach_m * taper + 0.25 * p.mesh_size_m) {
      refuse("lobe_axial_spread_m", p.lobe_axial_spread_m,
             "an outward lobe this narrow folds back over the tapered wing; with lobe_reach_m = " +
                 format_number(p.lobe_reach_m) + " m it must exceed " +
                 format_number(p.lobe_reach_m * taper + 0.25 * p.mesh_size_m) +
                 " m (or reduce lobe_reach_m, or raise top_width_ratio)");
    }
    // The lobe plane's steepness against the developed plane (its setback per metre across
    // and up): near 90 deg the lobe lies almost along the motion, a fin that the slab cannot
    // be thickened around without its faces crossing.
    const double tan_lobe = std::tan(p.lobe_sweep_deg * deg);
    const double dA_dh = -taper;
    const double dF_dh = -wing_length * (1.0 - p.top_width_ratio) / p.blade_height_m *
                             std::sin(p.sweep_angle_deg * deg) +
                         std::tan(p.tilt_deg * deg);
    const double lobe_steepness = std::hypot(tan_lobe, dF_dh - dA_dh * tan_lobe);
    if (lobe_steepness > 9.0) {
      refuse("lobe_sweep_deg", p.lobe_sweep_deg,
             "the lobe surface would lie within " +
                 format_number(std::atan(1.0 / lobe_steepness) / deg) +
                 " deg of the direction of motion (steepness " + format_number(lobe_steepness) +
                 ", at most 9): reduce lobe_sweep_deg or raise top_width_ratio");
    }
  }
  const double top_axial_width =
      p.nose_width_m + 2.0 * wing_length * p.top_width_ratio * std::cos(p.sweep_angle_deg * deg);
  if (p.rear_extension_m > 0.0 && p.rear_width_ratio * top_axial_width < p.mesh_size_m) {
    refuse("rear_width_ratio", p.rear_width_ratio,
           "gives a rear surface narrower than one mesh cell; the wings' top is " +
               format_number(top_axial_width) + " m wide");
  }
  double inner_reach = p.blade_height_m + p.rear_extension_m;
  if (lobes && p.lobe_direction == LobeDirection::inward) {
    inner_reach = std::max(inner_reach, p.blade_height_m + p.lobe_reach_m);
  }
  if (r_out - inner_reach < p.mounting_radius_m + 0.005) {
    refuse("blade_height_m", p.blade_height_m,
           "the blade (with rear surface and lobes) would reach into the shaft: its inner edge at "
           "radius " + format_number(r_out - inner_reach) + " m must stay 5 mm outside "
           "mounting_radius_m = " + format_number(p.mounting_radius_m) + " m");
  }
  const double rod_end_radius = p.mounting_radius_m + p.rod_length_m;
  if (rod_end_radius >= p.drum_radius_m) {
    refuse("rod_length_m", p.rod_length_m,
           "a rod longer than the drum radius: mounting_radius_m + rod_length_m = " +
               format_number(rod_end_radius) + " m must stay below drum_radius_m = " +
               format_number(p.drum_radius_m) + " m");
  }
  const double rod_end_height = r_out - rod_end_radius;
  if (rod_end_height < p.blade_thickness_m) {
    refuse("rod_length_m", p.rod_length_m,
           "the rod would pass through the blade's outer edge; it must end at least one blade "
           "thickness above it, i.e. rod_length_m <= " +
               format_number(r_out - p.blade_thickness_m - p.mounting_radius_m) + " m");
  }
  if (rod_end_height > p.blade_height_m) {
    refuse("rod_length_m", p.rod_length_m,
           "the rod does not reach the wings; it must end within blade_height_m of the outer "
           "edge, i.e. rod_length_m >= " +
               format_number(r_out - p.blade_height_m - p.mounting_radius_m) + " m");
  }
  if (p.rod_profile == RodProfile::naca && p.rod_thickness_m > 0.4 * p.rod_chord_m) {
    refuse("rod_thickness_m", p.rod_thickness_m,
           "a NACA section thicker than 40% of its chord; at most " +
               format_number(0.4 * p.rod_chord_m) + " m for rod_chord_m = " +
               format_number(p.rod_chord_m) + " m");
  }
  if (p.bottom_surface) {
    const double bottom_thickness = 0.5 * p.blade_thickness_m;
    const double slab = p.blade_thickness_m /
                        std::cos(std::atan(std::hypot(std::tan(p.sweep_angle_deg * deg),
                                                      std::tan(p.tilt_deg * deg))));
    if (bottom_thickness * std::tan(p.tilt_deg * deg) >= slab) {
      refuse("tilt_deg", p.tilt_deg, "too steep to join the bottom surface to the wings");
    }
  }
  const double max_setback = wing_length * std::sin(p.sweep_angle_deg * deg) +
                             inner_reach * std::tan(p.tilt_deg * deg);
  if (max_setback / r_out > 0.9 * std::numbers::pi) {
    refuse("blade_width_m", p.blade_width_m, "the blade would wrap around the shaft");
  }
}

}  // namespace plowshare::geometry
