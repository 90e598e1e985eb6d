#include "geometry/MixerParts.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/CanonicalMesh.h"
#include "DevelopedSlab.h"
#include "DrumWallMap.h"
#include "MeshRepair.h"
#include "MeshUnion.h"
#include "OrientSolid.h"
#include "geometry/GeometryError.h"
#include "geometry/MeshMetrics.h"
#include "geometry/Placement.h"
#include "geometry/PlowshareBuilder.h"
#include "geometry/Primitives.h"

namespace plowshare::geometry {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void require(bool ok, const std::string& what) {
  if (!ok) throw GeometryError(what);
}

TriangleMesh relabel(TriangleMesh m, const std::string& label) {
  m.patch_names = {label};
  m.face_patch.assign(m.triangles.size(), 0);
  return m;
}

// The union's doubles rounded back: merge what the rounding brought within nanometres.
TriangleMesh joined(const std::vector<TriangleMesh>& parts, const std::string& name) {
  std::vector<std::string> repairs;
  return canonical_mesh(detail::repair_triangle_soup(detail::union_of_solids(parts), name, repairs));
}

}  // namespace

TriangleMesh build_scraper(const ScraperParameters& p, double drum_length_m, bool at_min_end) {
  require(p.clearance_m > 0.0 && p.clearance_m < 0.2 * p.drum_radius_m,
          "scraper clearance_m must be in (0, 0.2 drum_radius_m)");
  require(p.end_clearance_m > 0.0, "scraper end_clearance_m must be > 0");
  require(p.angle_deg >= 0.0 && p.angle_deg <= 60.0, "scraper angle_deg must be in [0, 60]");
  require(p.width_m > 2 * p.mesh_size_m && p.height_m > 2 * p.mesh_size_m,
          "scraper width_m and height_m must exceed two mesh cells");
  const double axial = p.width_m * std::cos(p.angle_deg * kDeg);
  require(p.end_clearance_m + axial < 0.5 * drum_length_m, "scraper does not fit in half the drum length");
  const double r_out = p.drum_radius_m - p.clearance_m;
  const double arm_end = r_out - 0.25 * p.height_m;
  require(arm_end > p.mounting_radius_m + 0.01, "scraper arm too short: mounting_radius_m too large");
  const double tan_a = std::tan(p.angle_deg * kDeg);
  const double offset = p.thickness_m * std::sqrt(1.0 + tan_a * tan_a);
  // The arm's leading face meets the blade at mid-thickness on the arm's trailing side, so the
  // arm never shows through the working face.
  const double a_mid = 0.5 * axial;
  const double front_at_arm = (a_mid + 0.5 * p.arm_width_m) * tan_a;
  const double lead = (front_at_arm + 0.5 * offset) / r_out +
                      std::atan(0.5 * p.arm_width_m / arm_end);

  detail::SlabSpec spec;
  spec.max_edge_m = p.mesh_size_m;
  detail::SlabPatch blade;
  blade.front_label = "scraper_face";
  blade.back_offset = {0.0, offset, 0.0};
  blade.u_stretch = std::sqrt(1.0 + tan_a * tan_a);
  blade.outline = {{0.0, 0.0}, {axial, 0.0}, {axial, p.height_m}, {0.0, p.height_m}};
  spec.patches = {blade};
  spec.front = [tan_a](double a, double h, std::size_t) { return Vec3{a, a * tan_a, h}; };
  const detail::DrumWallMap map{r_out, lead};
  spec.to_world = [map](const Vec3& d) { return map.to_world(d); };
  spec.back_label = "scraper_back";
  spec.edge_label = "scraper_edge";
  TriangleMesh plate = detail::build_developed_slab(spec);
  TriangleMesh arm = relabel(
      make_box_mesh({0.5 * (p.mounting_radius_m + arm_end), a_mid, 0.0},
                    {arm_end - p.mounting_radius_m, p.arm_width_m, p.arm_width_m}, p.mesh_size_m),
      "scraper_arm");
  TriangleMesh scraper = joined({plate, arm}, "scraper");
  for (auto& v : scraper.vertices) v.y = at_min_end ? p.end_clearance_m + v.y : drum_length_m - p.end_clearance_m - v.y;
  if (!at_min_end) detail::orient_outward(scraper);
  return scraper;
}

TriangleMesh build_chopper(const ChopperParameters& p) {
  require(p.blades_per_stack >= 1 && p.blades_per_stack <= 6, "chopper blades_per_stack must be 1 to 6");
  require(p.stacks >= 1 && p.stacks <= 8, "chopper stacks must be 1 to 8");
  require(p.blade_radius_m > 1.5 * p.hub_radius_m, "chopper blade_radius_m must exceed 1.5 hub_radius_m");
  require(p.blade_thickness_m > 0.0 && p.blade_width_m > p.blade_thickness_m,
          "chopper blades need 0 < blade_thickness_m < blade_width_m");
  const double spacing = p.hub_length_m / (p.stacks + 1);
  require(spacing > p.blade_width_m, "chopper stacks overlap: raise hub_length_m or lower stacks");
  // Hub along +x: the +y cylinder turned by 90 deg about z.
  TriangleMesh hub = relabel(make_cylinder_mesh(p.hub_radius_m, -0.5 * p.hub_length_m, p.hub_length_m, 32,
                                                p.mesh_size_m, "hub"), "chopper_hub");
  for (auto& v : hub.vertices) v = {v.y, -v.x, v.z};
  std::vector<TriangleMesh> parts = {hub};
  for (int s = 0; s < p.stacks; ++s) {
    const double x = -0.5 * p.hub_length_m + (s + 1) * spacing;
    for (int b = 0; b < p.blades_per_stack; ++b) {
      // Stacks are staggered so the cut is spread around the turn.
      const double angle = std::numbers::pi * (b + 0.5 * (s % 2)) / p.blades_per_stack;
      TriangleMesh blade = relabel(make_box_mesh({x, 0.0, 0.0}, {p.blade_thickness_m, 2 * p.blade_radius_m, p.blade_width_m},
                                                 p.mesh_size_m), "chopper_blade");
      const double c = std::cos(angle), sn = std::sin(angle);
      for (auto& v : blade.vertices) v = {v.x, c * v.y - sn * v.z, sn * v.y + c * v.z};
      parts.push_back(blade);
    }
  }
  return joined(parts, "chopper");
}

TriangleMesh build_hopper(const HopperParameters& p) {
  require(p.bottom_radius_m > 0.0 && p.top_radius_m >= p.bottom_radius_m,
          "hopper needs 0 < bottom_radius_m <= top_radius_m");
  require(p.height_m > 0.0 && p.wall_thickness_m > 0.0 && p.segments >= 8,
          "hopper needs a positive height and wall thickness and at least 8 segments");
  TriangleMesh m;
  const auto wall_in = m.patch_index("hopper_inner");
  const auto wall_out = m.patch_index("hopper_outer");
  const auto rims = m.patch_index("hopper_rim");
  const auto n = static_cast<std::uint32_t>(p.segments);
  // Rings: 0 inner bottom, 1 inner top, 2 outer bottom, 3 outer top.
  const double radii[4] = {p.bottom_radius_m, p.top_radius_m, p.bottom_radius_m + p.wall_thickness_m,
                           p.top_radius_m + p.wall_thickness_m};
  const double heights[4] = {0.0, p.height_m, 0.0, p.height_m};
  for (int ring = 0; ring < 4; ++ring) {
    for (std::uint32_t i = 0; i < n; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / n;
      m.vertices.push_back({radii[ring] * std::cos(phi), radii[ring] * std::sin(phi), heights[ring]});
    }
  }
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, std::uint16_t label) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
    m.face_patch.push_back(label);
    m.face_patch.push_back(label);
  };
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    quad(2 * n + i, 2 * n + j, 3 * n + j, 3 * n + i, wall_out);  // outer wall
    quad(i, n + i, n + j, j, wall_in);                            // inner wall
    quad(n + i, 3 * n + i, 3 * n + j, n + j, rims);               // top rim
    quad(i, j, 2 * n + j, 2 * n + i, rims);                       // bottom rim
  }
  detail::orient_outward(m);
  return m;
}

std::vector<MixerPart> build_mixer(const MixerLayout& L) {
  require(L.drum_radius_m > 0.0 && L.drum_length_m > 0.0, "mixer drum needs a positive radius and length");
  require(L.plowshare_axial_positions_m.size() == L.plowshare_angles_deg.size(),
          "mixer needs one angle per plowshare axial position");
  std::vector<MixerPart> parts;
  parts.push_back({"drum", make_drum_mesh(L.drum_radius_m, L.drum_length_m), false});
  parts.push_back({"shaft", make_shaft_mesh(L.shaft_radius_m, L.drum_length_m), true});
  struct Swept {
    std::string name;
    double y_min, y_max, r_min, r_max;
  };
  std::vector<Swept> swept;
  PlowshareParameters plow = L.plowshare;
  plow.drum_radius_m = L.drum_radius_m;
  const TriangleMesh plowshare = build_plowshare(plow);
  for (std::size_t k = 0; k < L.plowshare_axial_positions_m.size(); ++k) {
    const std::string name = "plowshare_" + std::to_string(k + 1);
    TriangleMesh placed = place_on_shaft(plowshare, L.plowshare_angles_deg[k], L.plowshare_axial_positions_m[k]);
    const MeshMetrics m = compute_mesh_metrics(placed);
    require(m.axial_min_m > 0.0 && m.axial_max_m < L.drum_length_m, name + " does not fit between the end plates");
    swept.push_back({name, m.axial_min_m, m.axial_max_m, m.radial_min_m, m.radial_max_m});
    parts.push_back({name, std::move(placed), true});
  }
  ScraperParameters sp = L.scraper;
  sp.drum_radius_m = L.drum_radius_m;
  for (std::size_t k = 0; k < L.scraper_angles_deg.size(); ++k) {
    const bool at_min = k % 2 == 0;
    const std::string name = at_min ? "scraper_min" : "scraper_max";
    TriangleMesh scraper = place_on_shaft(build_scraper(sp, L.drum_length_m, at_min), L.scraper_angles_deg[k], 0.0);
    const MeshMetrics m = compute_mesh_metrics(scraper);
    swept.push_back({name, m.axial_min_m, m.axial_max_m, m.radial_min_m, m.radial_max_m});
    parts.push_back({name, std::move(scraper), true});
  }
  // The chopper enters through the side wall; its blades must stay out of the annulus that
  // the shaft's parts sweep.
  TriangleMesh chopper = build_chopper(L.chopper);
  const double centre_r = L.drum_radius_m - L.chopper.blade_radius_m - 0.01;
  const double c = std::cos(L.chopper_entry_angle_deg * kDeg), s = std::sin(L.chopper_entry_angle_deg * kDeg);
  for (auto& v : chopper.vertices) {
    const Vec3 local{v.x + centre_r, v.y + L.chopper_axial_position_m, v.z};
    v = {c * local.x + s * local.z, local.y, -s * local.x + c * local.z};
  }
  const MeshMetrics cm = compute_mesh_metrics(chopper);
  for (const auto& w : swept) {
    const bool axial_overlap = cm.axial_min_m < w.y_max && w.y_min < cm.axial_max_m;
    const bool radial_overlap = cm.radial_max_m > w.r_min;
    require(!(axial_overlap && radial_overlap),
            "the chopper (y " + std::to_string(cm.axial_min_m) + " to " + std::to_string(cm.axial_max_m) +
                " m) would be hit by " + w.name + " (y " + std::to_string(w.y_min) + " to " +
                std::to_string(w.y_max) + " m, radius from " + std::to_string(w.r_min) +
                " m): move chopper_axial_position_m or the plowshares");
  }
  parts.push_back({"chopper", std::move(chopper), false});
  TriangleMesh hopper = build_hopper(L.hopper);
  for (auto& v : hopper.vertices) v = {v.x, v.y + L.hopper_axial_position_m, v.z + L.drum_radius_m};
  parts.push_back({"hopper", std::move(hopper), false});
  return parts;
}

}  // namespace plowshare::geometry
