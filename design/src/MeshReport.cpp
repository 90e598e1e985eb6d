#include "design/MeshReport.h"

#include <iomanip>
#include <nlohmann/json.hpp>

namespace plowshare::design {

MeshReport make_mesh_report(const std::string& source, const geometry::TriangleMesh& mesh) {
  return {source, geometry::compute_mesh_metrics(mesh), geometry::check_mesh(mesh), {}, {}};
}

namespace {
const char* yes_no(bool b) { return b ? "yes" : "NO"; }
}  // namespace

void print_mesh_report_table(const MeshReport& r, std::ostream& out) {
  const auto& m = r.metrics;
  const auto& c = r.checks;
  auto row = [&](const std::string& name, const std::string& value) {
    out << "  " << std::left << std::setw(34) << name << value << '\n';
  };
  auto num = [](double v, int precision = 6) {
    std::ostringstream s;
    s << std::setprecision(precision) << v;
    return s.str();
  };
  out << r.source << '\n';
  row("vertices", std::to_string(m.vertex_count));
  row("faces", std::to_string(m.face_count));
  row("total area [m2]", num(m.total_area_m2));
  row("working-surface area [m2]", num(m.working_area_m2) + "  (" + m.working_area_basis + ")");
  row("axial width [m]", num(m.axial_width_m) + "  (y from " + num(m.axial_min_m, 4) + " to " +
                             num(m.axial_max_m, 4) + ")");
  row("radial extent [m]", num(m.radial_min_m, 4) + " to " + num(m.radial_max_m, 4));
  row("volume [m3]", num(m.volume_m3));
  row("centroid [m]", "(" + num(m.centroid_m.x, 4) + ", " + num(m.centroid_m.y, 4) + ", " +
                          num(m.centroid_m.z, 4) + ")");
  row("working-surface lever arm [m]", num(m.working_lever_arm_m));
  for (const auto& p : m.patch_areas) {
    row("  area " + p.name + (p.working ? " (working)" : "") + " [m2]", num(p.area_m2));
  }
  out << "  checks\n";
  row("  closed", yes_no(c.closed()));
  row("  2-manifold", yes_no(c.two_manifold()));
  row("  outward oriented", yes_no(c.outward_oriented()));
  row("  free of self-intersections",
      c.self_intersections_checked ? yes_no(c.self_intersection_free()) : "not checked");
  row("  degenerate faces", std::to_string(c.degenerate_faces));
  row("  connected components", std::to_string(c.connected_components));
  row("  valid solid", yes_no(c.valid_solid()));
  for (const auto& p : c.problems) out << "    problem: " << p << '\n';
  for (const auto& p : r.repairs) out << "    repaired: " << p << '\n';
  for (const auto& p : r.warnings) out << "    warning: " << p << '\n';
}

std::string mesh_report_json(const MeshReport& r) {
  using nlohmann::json;
  const auto& m = r.metrics;
  const auto& c = r.checks;
  json patches = json::object();
  for (const auto& p : m.patch_areas) patches[p.name] = p.area_m2;
  json j = {
      {"source", r.source},
      {"axis", {{"origin_m", {0.0, 0.0, 0.0}}, {"direction", {0.0, 1.0, 0.0}}}},
      {"vertex_count", m.vertex_count},
      {"face_count", m.face_count},
      {"total_area_m2", m.total_area_m2},
      {"working_area_m2", m.working_area_m2},
      {"working_area_basis", m.working_area_basis},
      {"axial_width_m", m.axial_width_m},
      {"axial_min_m", m.axial_min_m},
      {"axial_max_m", m.axial_max_m},
      {"radial_min_m", m.radial_min_m},
      {"radial_max_m", m.radial_max_m},
      {"volume_m3", m.volume_m3},
      {"centroid_m", {m.centroid_m.x, m.centroid_m.y, m.centroid_m.z}},
      {"working_lever_arm_m", m.working_lever_arm_m},
      {"patch_areas_m2", patches},
      {"checks",
       {{"closed", c.closed()},
        {"two_manifold", c.two_manifold()},
        {"outward_oriented", c.outward_oriented()},
        {"self_intersections_checked", c.self_intersections_checked},
        {"self_intersection_free", c.self_intersection_free()},
        {"border_edges", c.border_edges},
        {"non_manifold_edges", c.non_manifold_edges},
        {"non_manifold_vertices", c.non_manifold_vertices},
        {"inconsistent_edges", c.inconsistent_edges},
        {"degenerate_faces", c.degenerate_faces},
        {"self_intersecting_pairs", c.self_intersecting_pairs},
        {"connected_components", c.connected_components},
        {"valid_solid", c.valid_solid()},
        {"problems", c.problems}}},
      {"repairs", r.repairs},
      {"warnings", r.warnings},
  };
  return j.dump(2);
}

}  // namespace plowshare::design
