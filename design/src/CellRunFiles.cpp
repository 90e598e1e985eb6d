#include "design/CellRunFiles.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "design/AtomicFile.h"
#include "dem/Hdf5Tables.h"
#include "dem/SetupDigest.h"

namespace plowshare::design {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  }
  void text(const std::string& s) {
    bytes(s.data(), s.size());
    bytes("\0", 1);
  }
};

dem::Hdf5Dataset column(std::string name, std::string unit, std::size_t columns = 1) {
  dem::Hdf5Dataset d;
  d.name = std::move(name);
  d.unit = std::move(unit);
  d.columns = columns;
  return d;
}

json vec_json(const dem::Vec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

std::string cell_input_hash(const geometry::TriangleMesh& blade, const PlowshareCellInput& in,
                            const PlowshareCell& cell) {
  Fnv1a f;
  f.text(PLOWSHARE_VERSION_TEXT);
  f.bytes(&kCellRunRevision, sizeof kCellRunRevision);
  // The scenario as built: what the cell's own constants (lattice, jitter, seeds, steel)
  // made of the inputs.
  const dem::SimulationSettings& sc = cell.settings;
  for (const auto& p : sc.particles) {
    const double v[7] = {p.position_m.x, p.position_m.y, p.position_m.z, p.velocity_m_s.x,
                         p.velocity_m_s.y, p.velocity_m_s.z, p.radius_m};
    f.bytes(v, sizeof v);
  }
  for (const auto& c : sc.clumps) {
    const double v[10] = {c.position_m.x, c.position_m.y, c.position_m.z, c.orientation.w, c.orientation.x,
                          c.orientation.y, c.orientation.z, c.velocity_m_s.x, c.velocity_m_s.y, c.velocity_m_s.z};
    f.bytes(v, sizeof v);
  }
  for (const auto& t : sc.clump_templates) {
    for (const auto& m : t.members) {
      const double v[4] = {m.centre_m.x, m.centre_m.y, m.centre_m.z, m.radius_m};
      f.bytes(v, sizeof v);
    }
  }
  for (const auto& m : sc.materials) {
    const double v[6] = {m.youngs_modulus_pa, m.poisson_ratio, m.density_kg_m3, m.restitution, m.friction,
                         m.rolling_resistance};
    f.bytes(v, sizeof v);
  }
  for (const auto& w : sc.walls) {
    const double v[5] = {w.axis_start_m.y, w.radius_m, w.length_m, double(w.material), double(int(w.shape))};
    f.bytes(v, sizeof v);
  }
  const double run[4] = {sc.max_impact_speed_m_s, sc.time_step_s, sc.gravity_m_s2.z, sc.skin_m};
  f.bytes(run, sizeof run);
  // Every part of the engine's set-up that a checkpoint is checked against, the contact models
  // and pair coefficients among them: a change the lines above do not see still makes a new run.
  const dem::SetupDigest setup = dem::setup_digest(sc, sc.time_step_s);
  for (std::uint64_t d : setup.values()) f.bytes(&d, sizeof d);
  const int revolutions = in.fidelity.revolutions_averaged;
  f.bytes(&revolutions, sizeof revolutions);
  for (const auto& v : blade.vertices) {
    const double xyz[3] = {v.x, v.y, v.z};
    f.bytes(xyz, sizeof xyz);
  }
  for (const auto& t : blade.triangles) f.bytes(t.data(), sizeof t);
  for (auto p : blade.face_patch) f.bytes(&p, sizeof p);
  for (const auto& n : blade.patch_names) f.text(n);
  const PowderMaterial& m = in.material;
  const json inputs = {
      {"material",
       {m.name, int(m.shape), m.density_kg_m3, m.youngs_modulus_pa, m.poisson_ratio, m.restitution,
        m.friction, m.rolling_resistance, m.wall_restitution, m.wall_friction, m.wall_rolling_resistance,
        m.bulk_solid_fraction}},
      {"cell",
       {in.cell.drum_radius_m, in.cell.drum_length_m, in.cell.bulk_fill_fraction, in.cell.fill_mass_kg,
        in.cell.shaft_acceleration_rad_s2, in.cell.shaft_speed_rad_s, in.cell.wall_youngs_modulus_pa}},
      {"fidelity",
       {in.fidelity.particle_radius_m, in.fidelity.duration_s, in.fidelity.output_interval_s,
        in.fidelity.snapshot_interval_s}}};
  f.text(inputs.dump());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)f.h);
  return hex;
}

void write_run_record(const fs::path& path, const std::string& input_hash, const CellRunRecord& r) {
  json history = json::array();
  for (const auto& s : r.history) {
    history.push_back({s.time_s, s.rod_angle_rad, s.moment_nm, s.net_axial_force_n,
                       s.left_wing_axial_force_n, s.right_wing_axial_force_n});
  }
  json passes = json::array();
  for (const auto& p : r.passes) passes.push_back({p.engaged_particles, p.mean_abs_axial_displacement_m});
  json patches = json::array();
  for (const auto& p : r.patch_forces) patches.push_back({{"patch", p.patch}, {"mean_force_n", vec_json(p.mean_force_n)}});
  json j = {{"input_hash", input_hash},
            {"particles", r.particles},
            {"steps", r.steps},
            {"time_step_s", r.time_step_s},
            {"wall_s", r.wall_s},
            {"particle_steps_per_s", r.particle_steps_per_s},
            {"warnings", r.warnings},
            {"continued_at_s", r.continued_at_s},
            {"history_columns",
             {"time_s", "rod_angle_rad", "moment_nm", "net_axial_force_n", "left_wing_axial_force_n",
              "right_wing_axial_force_n"}},
            {"history", history},
            {"passes_columns", {"engaged_particles", "mean_abs_axial_displacement_m"}},
            {"passes", passes},
            {"patch_forces", patches}};
  if (r.dispersion) {
    j["dispersion"] = {{"coefficient_m2_s", r.dispersion->coefficient_m2_s},
                       {"intercept_m2", r.dispersion->intercept_m2},
                       {"lags", r.dispersion->lags}};
  } else {
    j["dispersion_note"] = r.dispersion_note;
  }
  write_text_atomically(path, j.dump() + "\n");
}

std::optional<CellRunRecord> read_run_record(const fs::path& path, const std::string& input_hash) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const json j = json::parse(in);
    if (j.at("input_hash").get<std::string>() != input_hash) return std::nullopt;
    CellRunRecord r;
    r.particles = j.at("particles").get<std::size_t>();
    r.steps = j.at("steps").get<std::uint64_t>();
    r.time_step_s = j.at("time_step_s").get<double>();
    r.wall_s = j.at("wall_s").get<double>();
    r.particle_steps_per_s = j.at("particle_steps_per_s").get<double>();
    r.warnings = j.at("warnings").get<std::vector<std::string>>();
    r.continued_at_s = j.value("continued_at_s", std::vector<double>{});
    for (const auto& row : j.at("history")) {
      r.history.push_back({row.at(0).get<double>(), row.at(1).get<double>(), row.at(2).get<double>(),
                           row.at(3).get<double>(), row.at(4).get<double>(), row.at(5).get<double>()});
    }
    for (const auto& row : j.at("passes")) r.passes.push_back({row.at(0).get<int>(), row.at(1).get<double>()});
    for (const auto& p : j.at("patch_forces")) {
      const auto& f = p.at("mean_force_n");
      r.patch_forces.push_back({p.at("patch").get<std::string>(), {f.at(0).get<double>(), f.at(1).get<double>(), f.at(2).get<double>()}});
    }
    if (j.contains("dispersion")) {
      const auto& d = j.at("dispersion");
      r.dispersion = DispersionFit{d.at("coefficient_m2_s").get<double>(), d.at("intercept_m2").get<double>(),
                                   d.at("lags").get<int>()};
    } else {
      r.dispersion_note = j.value("dispersion_note", std::string());
    }
    return r;
  } catch (const json::exception&) {
    return std::nullopt;  // a damaged record: the run is done again
  }
}

bool complete_run_file(const fs::path& h5_path) {
  for (const char* dataset : {"/metrics/load_history/moment_nm", "/metrics/revolutions/moment_max_nm",
                              "/force_map/mean_force_magnitude_n"})
    if (!dem::hdf5_has_dataset(h5_path.string(), dataset)) return false;
  return true;
}

void append_run_results(const fs::path& h5_path, const PlowshareCell& cell, const CellRunRecord& r,
                        const PlowshareLoadSummary& summary) {
  using dem::Hdf5Dataset;
  std::vector<Hdf5Dataset> history(7);
  const char* names[] = {"time_s", "rod_angle_rad", "moment_nm", "net_axial_force_n",
                         "left_wing_axial_force_n", "right_wing_axial_force_n", "lateral_force_n"};
  const char* units[] = {"s", "rad", "N m", "N", "N", "N", "N"};
  for (int k = 0; k < 7; ++k) {
    history[k].name = names[k];
    history[k].unit = units[k];
  }
  for (const auto& s : r.history) {
    const double v[7] = {s.time_s, s.rod_angle_rad, s.moment_nm, s.net_axial_force_n,
                         s.left_wing_axial_force_n, s.right_wing_axial_force_n, lateral_force_n(s)};
    for (int k = 0; k < 7; ++k) history[k].real.push_back(v[k]);
  }
  auto fail_on = [&](dem::ErrorText e) {
    if (e) throw std::runtime_error(*e);
  };
  fail_on(dem::append_hdf5_group(h5_path.string(), "/metrics/load_history", history,
                                 {{"definition", "interval means over each output interval; docs/metrics.md"}}));

  std::vector<Hdf5Dataset> revs = {
      column("start_time_s", "s"), column("end_time_s", "s"), column("moment_max_nm", "N m"), column("lateral_force_max_n", "N"),
      column("moment_at_bottom_nm", "N m"), column("lateral_force_at_bottom_n", "N"), column("net_axial_force_at_bottom_n", "N"),
      column("force_per_moment_at_bottom_1_m", "1/m"), column("force_per_moment_of_maxima_1_m", "1/m"),
      column("moment_per_area_n_m", "N m/m^2"), column("moment_per_width_n", "N m/m")};
  for (const auto& v : summary.revolutions) {
    const double row[] = {v.start_time_s, v.end_time_s, v.moment_max_nm, v.lateral_force_max_n,
                          v.moment_at_bottom_nm, v.lateral_force_at_bottom_n, v.net_axial_force_at_bottom_n,
                          v.force_per_moment_at_bottom_1_m, v.force_per_moment_of_maxima_1_m,
                          v.moment_per_area_n_m, v.moment_per_width_n};
    for (std::size_t k = 0; k < revs.size(); ++k) revs[k].real.push_back(row[k]);
  }
  fail_on(dem::append_hdf5_group(h5_path.string(), "/metrics/revolutions", revs));
  std::vector<Hdf5Dataset> passes = {column("engaged_particles", "1"), column("mean_abs_axial_displacement_m", "m")};
  for (const auto& p : r.passes) {
    passes[0].real.push_back(p.engaged_particles);
    passes[1].real.push_back(p.mean_abs_axial_displacement_m);
  }
  fail_on(dem::append_hdf5_group(h5_path.string(), "/metrics/passes", passes));

  const auto& mesh = cell.settings.meshes[cell.plowshare_mesh];
  Hdf5Dataset vertices = column("vertices_m", "m", 3), triangles = column("triangles", "1", 3),
              force = column("mean_force_n", "N", 3), magnitude = column("mean_force_magnitude_n", "N"),
              patch = column("patch", "1");
  for (const auto& v : mesh.vertices_m) vertices.real.insert(vertices.real.end(), {v.x, v.y, v.z});
  for (const auto& t : mesh.triangles) triangles.index.insert(triangles.index.end(), {t[0], t[1], t[2]});
  for (std::size_t t = 0; t < r.mean_triangle_force_n.size(); ++t) {
    const auto& f = r.mean_triangle_force_n[t];
    force.real.insert(force.real.end(), {f.x, f.y, f.z});
    magnitude.real.push_back(norm(f));
    patch.index.push_back(mesh.face_patch.empty() ? 0u : mesh.face_patch[t]);
  }
  std::string patch_list;
  for (const auto& n : mesh.patch_names) patch_list += (patch_list.empty() ? "" : ",") + n;
  fail_on(dem::append_hdf5_group(h5_path.string(), "/force_map", {vertices, triangles, force, magnitude, patch},
                                 {{"window", "after the ramp, from the first rod-up instant to the end"},
                                  {"frame", "blade rest frame (rod along +x)"},
                                  {"patch_names", patch_list}}));

  fs::path xdmf = h5_path;
  xdmf.replace_extension(".forcemap.xdmf");
  const std::string file = h5_path.filename().string();
  const std::size_t nt = mesh.triangles.size(), nv = mesh.vertices_m.size();
  std::string x = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"force_map\" GridType=\"Uniform\">\n";
  x += "   <Topology TopologyType=\"Triangle\" NumberOfElements=\"" + std::to_string(nt) + "\">\n";
  x += "    <DataItem Dimensions=\"" + std::to_string(nt) + " 3\" NumberType=\"UInt\" Precision=\"4\" Format=\"HDF\">" +
       file + ":/force_map/triangles</DataItem>\n   </Topology>\n";
  x += "   <Geometry GeometryType=\"XYZ\">\n    <DataItem Dimensions=\"" + std::to_string(nv) +
       " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + file + ":/force_map/vertices_m</DataItem>\n   </Geometry>\n";
  auto attribute = [&](const char* name, const char* type, int cols, const char* number, int precision) {
    x += std::string("   <Attribute Name=\"") + name + "\" AttributeType=\"" + type + "\" Center=\"Cell\">\n";
    x += "    <DataItem Dimensions=\"" + std::to_string(nt) + (cols > 1 ? " " + std::to_string(cols) : "") +
         "\" NumberType=\"" + number + "\" Precision=\"" + std::to_string(precision) + "\" Format=\"HDF\">" + file +
         ":/force_map/" + name + "</DataItem>\n   </Attribute>\n";
  };
  attribute("mean_force_n", "Vector", 3, "Float", 8);
  attribute("mean_force_magnitude_n", "Scalar", 1, "Float", 8);
  attribute("patch", "Scalar", 1, "UInt", 4);
  x += "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_text_atomically(xdmf, x);
}

}  // namespace plowshare::design
