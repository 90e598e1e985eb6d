#include "design/GeometryCommand.h"

#include <iomanip>

#include "design/MeshReport.h"
#include "geometry/GeometryError.h"
#include "geometry/MeshIO.h"
#include "geometry/MixerParts.h"
#include "geometry/PlowshareBuilder.h"
#include "geometry/PlowshareParameterTable.h"

namespace plowshare::design {
namespace {

namespace fs = std::filesystem;
using geometry::GeometryError;

// Builds, checks and writes one design; refuses to write a mesh that is not a valid solid.
int build_and_write(const std::string& name, const geometry::PlowshareParameters& params,
                    const std::vector<fs::path>& outputs, bool ascii, bool json,
                    std::ostream& out, std::ostream& err) {
  const geometry::TriangleMesh mesh = geometry::build_plowshare(params);
  const MeshReport report = make_mesh_report(name, mesh);
  if (!report.checks.valid_solid()) {
    err << "design-study geometry: " << name << " is not a valid solid; nothing written\n";
    for (const auto& p : report.checks.problems) err << "  " << p << '\n';
    return 3;
  }
  for (const auto& path : outputs) {
    geometry::write_mesh(mesh, path, geometry::mesh_format_for(path, ascii));
  }
  if (json) {
    out << mesh_report_json(report) << '\n';
  } else {
    print_mesh_report_table(report, out);
    for (const auto& path : outputs) out << "  wrote " << path.string() << '\n';
  }
  return 0;
}

}  // namespace

int run_geometry_command(const GeometryRequest& request, std::ostream& out, std::ostream& err) {
  try {
    if (request.mixer) {
      if (request.out_dir.empty()) {
        err << "design-study geometry: --mixer needs --out-dir DIR\n";
        return 2;
      }
      geometry::MixerLayout layout;
      layout.plowshare = geometry::preset_parameters(request.preset);
      for (const auto& a : request.assignments) geometry::apply_plowshare_assignment(layout.plowshare, a);
      for (const auto& part : geometry::build_mixer(layout)) {
        const MeshReport report = make_mesh_report(part.name, part.mesh);
        if (!report.checks.valid_solid()) {
          err << "design-study geometry: mixer part " << part.name << " is not a valid solid: "
              << report.checks.problems.front() << '\n';
          return 3;
        }
        for (const char* ext : {".stl", ".ply"}) {
          geometry::write_mesh(part.mesh, request.out_dir / (part.name + ext));
        }
        out << "  " << part.name << (part.rotates_with_shaft ? " (turns with the shaft)" : "")
            << ": " << report.metrics.face_count << " faces, volume " << report.metrics.volume_m3
            << " m3\n";
      }
      out << "wrote the mixer's parts to " << request.out_dir.string() << '\n';
      return 0;
    }
    if (request.all_presets) {
      if (request.out_dir.empty()) {
        err << "design-study geometry: --all-presets needs --out-dir DIR\n";
        return 2;
      }
      int status = 0;
      for (auto name = geometry::preset_names(); *name; ++name) {
        auto params = geometry::preset_parameters(*name);
        for (const auto& a : request.assignments) geometry::apply_plowshare_assignment(params, a);
        const std::vector<fs::path> outputs = {request.out_dir / (std::string(*name) + ".stl"),
                                               request.out_dir / (std::string(*name) + ".ply")};
        status = std::max(status, build_and_write(*name, params, outputs, request.ascii,
                                                  request.json, out, err));
      }
      return status;
    }
    auto params = geometry::preset_parameters(request.preset);
    for (const auto& a : request.assignments) geometry::apply_plowshare_assignment(params, a);
    std::vector<fs::path> outputs;
    if (!request.out.empty()) outputs.push_back(request.out);
    return build_and_write(request.preset, params, outputs, request.ascii, request.json, out, err);
  } catch (const GeometryError& e) {
    err << "design-study geometry: " << e.what() << '\n';
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    err << "design-study geometry: " << e.what() << '\n';
    return 2;
  }
}

void print_parameter_table(const std::string& preset, std::ostream& out) {
  const auto params = geometry::preset_parameters(preset);
  out << std::left << std::setw(22) << "parameter" << std::setw(18) << ("value (" + preset + ")")
      << std::setw(26) << "allowed" << "meaning\n";
  for (const auto& s : geometry::plowshare_parameter_specs()) {
    std::string allowed;
    if (s.kind == geometry::ParameterKind::number) {
      std::ostringstream r;
      r << s.min_value << " .. " << s.max_value << ' ' << s.unit;
      allowed = r.str();
    } else if (s.kind == geometry::ParameterKind::boolean) {
      allowed = "true | false";
    } else {
      for (const auto& c : s.choices) allowed += (allowed.empty() ? "" : " | ") + c;
    }
    out << std::setw(22) << s.name << std::setw(18)
        << geometry::plowshare_parameter_value(params, s.name) << std::setw(26) << allowed
        << s.description << '\n';
  }
}

int run_inspect_command(const fs::path& mesh_path, bool json, std::ostream& out,
                        std::ostream& err) {
  try {
    const auto loaded = geometry::read_mesh(mesh_path);
    MeshReport report = make_mesh_report(mesh_path.string(), loaded.mesh);
    report.repairs = loaded.repairs;
    report.warnings = loaded.warnings;
    if (json) {
      out << mesh_report_json(report) << '\n';
    } else {
      print_mesh_report_table(report, out);
    }
    return report.checks.valid_solid() ? 0 : 3;
  } catch (const GeometryError& e) {
    err << "design-study inspect: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace plowshare::design
