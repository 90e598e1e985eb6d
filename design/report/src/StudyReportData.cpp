#include "design/report/StudyReportData.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "design/report/Numbers.h"
#include "dem/Hdf5Tables.h"

namespace plowshare::design::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string text_of(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return v.dump();
  if (v.is_number()) return significant(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  return v.dump();
}

// The first field of every data row of ranking.csv: the designs in ranking order.
std::vector<std::string> ranking_order(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> names;
  std::string line;
  if (!std::getline(in, line)) return names;  // the header
  while (std::getline(in, line)) {
    std::string field;
    if (!line.empty() && line[0] == '"') {
      for (std::size_t k = 1; k < line.size(); ++k) {
        if (line[k] == '"' && k + 1 < line.size() && line[k + 1] == '"') field += '"', ++k;
        else if (line[k] == '"') break;
        else field += line[k];
      }
    } else {
      field = line.substr(0, line.find(','));
    }
    if (!field.empty()) names.push_back(field);
  }
  return names;
}

// One column of a group; a note when it cannot be read.
std::vector<double> column(const fs::path& h5, const std::string& dataset, DesignReport& d) {
  auto r = dem::read_hdf5_dataset(h5.string(), dataset);
  if (!r) {
    d.notes.push_back(r.error());
    return {};
  }
  if (!r->real.empty()) return std::move(r->real);
  return {r->index.begin(), r->index.end()};
}

void read_run_file(const fs::path& h5, DesignReport& d) {
  if (!fs::exists(h5)) {
    d.notes.push_back(h5.filename().string() + " is missing: no curves or force map");
    return;
  }
  const std::string history = "/metrics/load_history/";
  d.time_s = column(h5, history + "time_s", d);
  d.shaft_angle_rad = column(h5, history + "rod_angle_rad", d);
  d.moment_nm = column(h5, history + "moment_nm", d);
  d.lateral_force_n = column(h5, history + "lateral_force_n", d);
  const std::size_t n = d.time_s.size();
  if (d.shaft_angle_rad.size() != n || d.moment_nm.size() != n || d.lateral_force_n.size() != n) {
    d.notes.push_back(h5.filename().string() + ": the load history's columns differ in length; no curves drawn");
    d.time_s.clear(), d.shaft_angle_rad.clear(), d.moment_nm.clear(), d.lateral_force_n.clear();
  }

  d.revolution_columns = {"start_time_s", "end_time_s", "moment_max_nm", "lateral_force_max_n",
                          "moment_at_bottom_nm", "lateral_force_at_bottom_n", "force_per_moment_at_bottom_1_m"};
  std::vector<std::vector<double>> columns;
  for (const auto& name : d.revolution_columns) columns.push_back(column(h5, "/metrics/revolutions/" + name, d));
  const std::size_t rows = columns[0].size();
  if (std::all_of(columns.begin(), columns.end(), [&](const auto& c) { return c.size() == rows; })) {
    for (std::size_t r = 0; r < rows; ++r) {
      std::vector<double> row;
      for (const auto& c : columns) row.push_back(c[r]);
      d.revolution_rows.push_back(std::move(row));
      d.revolution_windows.push_back({columns[0][r], columns[1][r]});
    }
  }

  auto vertices = dem::read_hdf5_dataset(h5.string(), "/force_map/vertices_m");
  auto triangles = dem::read_hdf5_dataset(h5.string(), "/force_map/triangles");
  const std::vector<double> force = column(h5, "/force_map/mean_force_magnitude_n", d);
  if (!vertices || !triangles) {
    d.notes.push_back(!vertices ? vertices.error() : triangles.error());
    return;
  }
  const auto& v = vertices->real;
  const auto& t = triangles->index;
  if (vertices->columns != 3 || triangles->columns != 3 || force.size() * 3 != t.size()) {
    d.notes.push_back(h5.filename().string() + ": /force_map's mesh and forces do not match; no force map drawn");
    return;
  }
  for (std::size_t k = 0; k + 2 < v.size(); k += 3) d.blade_vertices_m.push_back({v[k], v[k + 1], v[k + 2]});
  for (std::size_t k = 0; k + 2 < t.size(); k += 3) {
    if (std::max({t[k], t[k + 1], t[k + 2]}) >= d.blade_vertices_m.size()) {
      d.notes.push_back(h5.filename().string() + ": /force_map/triangles names a missing vertex; no force map drawn");
      d.blade_vertices_m.clear(), d.blade_triangles.clear();
      return;
    }
    d.blade_triangles.push_back({t[k], t[k + 1], t[k + 2]});
  }
  d.triangle_force_n = force;
}

DesignReport design_report(const json& entry, const fs::path& folder) {
  DesignReport d;
  d.name = entry.value("name", std::string("?"));
  if (entry.contains("source")) d.facts.push_back({"source", text_of(entry["source"])});
  if (entry.contains("overrides") && !entry["overrides"].empty()) {
    std::string o;
    for (const auto& s : entry["overrides"]) o += (o.empty() ? "" : ", ") + text_of(s);
    d.facts.push_back({"overrides", o});
  }
  if (entry.contains("geometry")) {
    const json& g = entry["geometry"];
    d.working_area_m2 = g.value("working_area_m2", 0.0);
    d.facts.push_back({"working-surface area", significant(d.working_area_m2) + " m\u00b2"});
    d.facts.push_back({"axial width", significant(g.value("axial_width_m", 0.0)) + " m"});
    d.facts.push_back({"faces", text_of(g.value("face_count", json(0)))});
  }
  d.pareto_rank = entry.contains("pareto_rank") ? std::optional<int>(entry["pareto_rank"].get<int>()) : std::nullopt;
  d.promoted = entry.value("promoted", false);
  const json& sim = entry.contains("simulation") ? entry["simulation"] : json();
  if (!sim.is_object()) {
    d.status = sim.is_string() ? sim.get<std::string>() : "not run";
    return d;
  }
  d.simulated = true;
  d.facts.push_back({"grains", text_of(sim.value("grains", json(0))) + " (" + sim.value("grain_shape", std::string("sphere")) +
                                   "s; " + text_of(sim.value("spheres", json(0))) + " spheres, " +
                                   significant(sim.value("fill_mass_kg", 0.0)) + " kg)"});
  d.facts.push_back({"run", std::string(sim.value("reused", false) ? "reused from an earlier study, " : "") +
                                significant(sim.value("wall_s", 0.0)) + " s, " +
                                significant(sim.value("particle_steps_per_s", 0.0)) + " particle-steps/s, time step " +
                                significant(sim.value("time_step_s", 0.0)) + " s"});
  if (sim.contains("input_hash")) d.facts.push_back({"input hash", text_of(sim["input_hash"])});
  if (sim.contains("metrics")) {
    for (const auto& [key, value] : sim["metrics"].items()) {
      if (value.is_object() && value.contains("mean"))
        d.metrics[key] = {value.value("mean", NAN), value.value("standard_deviation", NAN), value.value("count", 0)};
      else if (key == "axial_displacement_per_pass_m" && value.is_number())
        d.axial_displacement_per_pass_m = value.get<double>();
      else if (value.is_number() && key != "revolutions")
        d.metrics[key] = {value.get<double>(), NAN, 1};
    }
  }
  for (const auto& p : sim.value("patch_forces", json::array())) {
    const json f = p.value("mean_force_n", json::array({0.0, 0.0, 0.0}));
    d.patch_loads.push_back({p.value("patch", std::string("?")), f.size() == 3 ? f[1].get<double>() : NAN,
                             p.value("mean_force_magnitude_n", NAN)});
  }
  read_run_file(folder / sim.value("run_h5", "runs/" + d.name + ".h5"), d);
  return d;
}

}  // namespace

dem::Result<StudyReportData> read_study_report_data(const fs::path& folder) {
  using R = dem::Result<StudyReportData>;
  const fs::path study_json = folder / "study.json";
  std::ifstream in(study_json);
  if (!in) return R::failure(study_json.string() + ": cannot read it (is " + folder.string() + " a study's output folder?)");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    return R::failure(study_json.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("designs") || !j["designs"].is_array())
    return R::failure(study_json.string() + ": no list of designs: not a study's record");
  StudyReportData data;
  data.folder = folder;
  try {
    data.name = j.value("name", std::string("study"));
    if (j.contains("material")) {
      const json& m = j["material"];
      data.inputs.push_back({"material", m.value("name", std::string("?")) + " (" + m.value("shape", std::string("?")) +
                                             ", " + significant(m.value("density_kg_m3", 0.0)) + " kg/m\u00b3, friction " +
                                             significant(m.value("friction", 0.0)) + ", rolling resistance " +
                                             significant(m.value("rolling_resistance", 0.0)) + ")"});
    }
    if (j.contains("cell")) {
      const json& c = j["cell"];
      data.inputs.push_back({"cell", "drum radius " + significant(c.value("drum_radius_m", 0.0)) + " m, length " +
                                         significant(c.value("drum_length_m", 0.0)) + " m, fill fraction " +
                                         significant(c.value("bulk_fill_fraction", 0.0)) + ", shaft " +
                                         significant(c.value("shaft_speed_rad_s", 0.0)) + " rad/s after a ramp of " +
                                         significant(c.value("shaft_acceleration_rad_s2", 0.0)) + " rad/s\u00b2"});
    }
    if (j.contains("fidelity")) {
      const json& f = j["fidelity"];
      data.inputs.push_back({"fidelity", "particle radius " + significant(f.value("particle_radius_m", 0.0)) +
                                             " m, until t = " + significant(f.value("duration_s", 0.0)) + " s, " +
                                             text_of(f.value("revolutions_averaged", json(0))) +
                                             " revolutions averaged, sphere pairs in " +
                                             f.value("law_precision", std::string("double"))});
    }
    if (j.contains("ranking")) {
      for (const auto& o : j["ranking"].value("objectives", json::array()))
        data.objectives.push_back({o.value("metric", std::string()), o.value("goal", std::string())});
      data.sort_by = j["ranking"].value("sort_by", std::string());
    }
    if (j.contains("promotion"))
      data.inputs.push_back({"promotion", text_of(j["promotion"].value("count", json(0))) + " by " +
                                              j["promotion"].value("criterion", std::string())});
    if (j.contains("study_file")) {
      // As the user would type it from here: relative to the working folder when inside it.
      fs::path file = text_of(j["study_file"]);
      std::error_code ec;
      const fs::path relative = file.lexically_relative(fs::current_path(ec));
      if (!ec && !relative.empty() && *relative.begin() != "..") file = relative;
      data.inputs.push_back({"study file", file.string()});
    }
    if (j.contains("software"))
      data.inputs.push_back({"software", j["software"].value("name", std::string()) + " " +
                                             j["software"].value("version", std::string())});
    // The stages in the pipeline's order, any others after them.
    const json stages = j.value("stages", json::object());
    std::vector<std::string> order = {"geometry", "simulation", "ranking", "full_mixer"};
    for (const auto& [stage, status] : stages.items())
      if (std::find(order.begin(), order.end(), stage) == order.end()) order.push_back(stage);
    for (const auto& stage : order) {
      if (!stages.contains(stage)) continue;
      const json& status = stages[stage];
      data.stages.push_back({stage, status.is_object() ? status.value("status", status.dump()) : text_of(status)});
    }
    for (const auto& entry : j["designs"]) {
      data.designs.push_back(design_report(entry, folder));
      data.designs.back().study_index = data.designs.size() - 1;
    }
  } catch (const json::exception& e) {
    return R::failure(study_json.string() + ": a value has an unexpected type (" + e.what() + ")");
  }
  const std::vector<std::string> order = ranking_order(folder / "ranking.csv");
  auto place = [&](const DesignReport& d) {
    const auto at = std::find(order.begin(), order.end(), d.name);
    return d.pareto_rank && at != order.end() ? std::size_t(at - order.begin()) : order.size();
  };
  std::stable_sort(data.designs.begin(), data.designs.end(),
                   [&](const DesignReport& a, const DesignReport& b) { return place(a) < place(b); });
  return data;
}

}  // namespace plowshare::design::report
