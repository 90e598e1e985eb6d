#include "design/StudyRunner.h"

#include <chrono>
#include <nlohmann/json.hpp>

#include "design/AtomicFile.h"
#include "design/MeshReport.h"
#include "design/StudyFile.h"
#include "geometry/GeometryError.h"
#include "geometry/MeshIO.h"
#include "geometry/PlowshareBuilder.h"
#include "geometry/PlowshareParameterTable.h"

namespace plowshare::design {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json material_json(const PowderMaterial& m) {
  return {{"name", m.name},
          {"shape", m.shape == GrainShape::sphere ? "sphere" : "corn_starch_clump"},
          {"density_kg_m3", m.density_kg_m3},
          {"youngs_modulus_pa", m.youngs_modulus_pa},
          {"poisson_ratio", m.poisson_ratio},
          {"restitution", m.restitution},
          {"friction", m.friction},
          {"rolling_resistance", m.rolling_resistance},
          {"wall_restitution", m.wall_restitution},
          {"wall_friction", m.wall_friction},
          {"wall_rolling_resistance", m.wall_rolling_resistance}};
}

json parameters_json(const geometry::PlowshareParameters& p) {
  json j = json::object();
  for (const auto& spec : geometry::plowshare_parameter_specs()) {
    if (spec.kind == geometry::ParameterKind::number) {
      j[spec.name] = geometry::plowshare_parameter_number(p, spec.name);
    } else {
      j[spec.name] = geometry::plowshare_parameter_value(p, spec.name);
    }
  }
  return j;
}

}  // namespace

int run_study(const fs::path& study_path, const StudyRunOptions& options, std::ostream& out,
              std::ostream& err) {
  const auto started = std::chrono::steady_clock::now();
  StudyFile study;
  try {
    study = read_study_file(study_path);
  } catch (const StudyFileError& e) {
    err << "design-study: " << e.what() << '\n';
    return 2;
  }
  const fs::path dir = options.output_override.empty() ? study.output_dir : options.output_override;
  out << "study " << study.name << ": " << study.designs.size() << " designs, "
      << study.material.name << ", particle radius " << study.fidelity.particle_radius_m
      << " m -> " << dir.string() << '\n';

  json designs = json::array();
  try {
    for (const auto& d : study.designs) {
      const auto t0 = std::chrono::steady_clock::now();
      geometry::TriangleMesh mesh;
      std::vector<std::string> repairs;
      if (d.imported) {
        auto loaded = geometry::read_mesh(d.mesh_path);
        mesh = std::move(loaded.mesh);
        repairs = loaded.repairs;
      } else {
        mesh = geometry::build_plowshare(d.parameters);
      }
      const MeshReport report = make_mesh_report(d.name, mesh);
      if (!report.checks.valid_solid()) {
        err << "design-study: " << d.origin << ": design " << d.name << " is not a valid solid: "
            << report.checks.problems.front() << '\n';
        return 2;
      }
      geometry::write_mesh(mesh, dir / "designs" / (d.name + ".stl"));
      geometry::write_mesh(mesh, dir / "designs" / (d.name + ".ply"));
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      out << "  design " << d.name << ": working area " << report.metrics.working_area_m2
          << " m2, axial width " << report.metrics.axial_width_m << " m, "
          << report.metrics.face_count << " faces (" << seconds << " s)\n";
      json entry = {{"name", d.name},
                    {"origin", d.origin},
                    {"source", d.imported ? d.mesh_path.string() : "preset " + d.preset},
                    {"overrides", d.overrides},
                    {"mesh_stl", "designs/" + d.name + ".stl"},
                    {"mesh_ply", "designs/" + d.name + ".ply"},
                    {"geometry", json::parse(mesh_report_json(report))},
                    {"repairs", repairs},
                    {"simulation", "not run"}};
      if (!d.imported) entry["parameters"] = parameters_json(d.parameters);
      designs.push_back(entry);
    }
  } catch (const geometry::GeometryError& e) {
    err << "design-study: " << e.what() << '\n';
    return 2;
  }

  json objectives = json::array();
  for (const auto& o : study.objectives) {
    objectives.push_back({{"metric", o.metric}, {"goal", o.goal == Goal::maximize ? "maximize" : "minimize"}});
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const json resolved = {
      {"software", {{"name", "plowshare"}, {"version", PLOWSHARE_VERSION_TEXT}}},
      {"study_file", study.path.string()},
      {"name", study.name},
      {"threads", study.threads},
      {"material", material_json(study.material)},
      {"cell",
       {{"drum_radius_m", study.cell.drum_radius_m},
        {"drum_length_m", study.cell.drum_length_m},
        {"bulk_fill_fraction", study.cell.bulk_fill_fraction},
        {"fill_mass_kg", study.cell.fill_mass_kg},
        {"shaft_acceleration_rad_s2", study.cell.shaft_acceleration_rad_s2},
        {"shaft_speed_rad_s", study.cell.shaft_speed_rad_s}}},
      {"fidelity",
       {{"particle_radius_m", study.fidelity.particle_radius_m},
        {"duration_s", study.fidelity.duration_s},
        {"revolutions_averaged", study.fidelity.revolutions_averaged},
        {"output_interval_s", study.fidelity.output_interval_s},
        {"snapshot_interval_s", study.fidelity.snapshot_interval_s}}},
      {"ranking", {{"objectives", objectives}, {"sort_by", study.sort_by}}},
      {"promotion", {{"count", study.promotion.count}, {"criterion", study.promotion.criterion}}},
      {"designs", designs},
      {"stages",
       {{"geometry", "done"},
        {"simulation",
         "not available: the engine cannot load the plowshare mesh as a moving wall yet"},
        {"ranking", "not run"},
        {"full_mixer", "not run"}}},
      {"timings_s", {{"total", seconds}}},
  };
  write_text_atomically(dir / "study.json", resolved.dump(2) + "\n");
  out << "wrote " << (dir / "designs").string() << "/ and " << (dir / "study.json").string() << '\n';
  out << "simulation stage: not available in this build (the engine has no moving mesh walls "
         "yet); no metrics or ranking were produced\n";
  return 4;
}

}  // namespace plowshare::design
