#pragma once
// What a study's report shows, read from the files the study left in its output folder:
// study.json (inputs, stages, every design's metrics and ranks), ranking.csv (the order) and
// runs/<design>.h5 (the load history, the revolutions and the force map). Nothing here is
// recomputed from the simulation: the report shows what the files hold.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "design/report/MeshPicture.h"
#include "design/report/RevolutionCurves.h"
#include "dem/Result.h"

namespace plowshare::design::report {

using TextRows = std::vector<std::pair<std::string, std::string>>;

struct MetricSpreadValue {
  double mean = 0.0;
  double standard_deviation = 0.0;
  int count = 0;
};

struct PatchLoadValue {
  std::string patch;
  double axial_n = 0.0;
  double magnitude_n = 0.0;
};

struct DesignReport {
  std::string name;
  std::size_t study_index = 0;  // place in the study file: a design keeps its colour
  bool simulated = false;
  std::string status;  // why a design has no results (not run, run file unreadable)
  std::optional<int> pareto_rank;
  bool promoted = false;
  TextRows facts;  // source, geometry, grains, run time
  std::map<std::string, MetricSpreadValue> metrics;  // the summary keys of study.json
  std::optional<double> axial_displacement_per_pass_m;
  double working_area_m2 = 0.0;

  // /metrics/load_history
  std::vector<double> time_s, shaft_angle_rad, moment_nm, lateral_force_n;
  // /metrics/revolutions: column names and rows
  std::vector<std::string> revolution_columns;
  std::vector<std::vector<double>> revolution_rows;
  std::vector<RevolutionWindow> revolution_windows;
  // /force_map in the blade's rest frame
  std::vector<Point3> blade_vertices_m;
  std::vector<std::array<std::uint32_t, 3>> blade_triangles;
  std::vector<double> triangle_force_n;  // magnitude of the mean force on each triangle
  std::vector<PatchLoadValue> patch_loads;
  std::vector<std::string> notes;  // parts of the run file that could not be read
};

struct StudyReportData {
  std::filesystem::path folder;
  std::string name;
  TextRows inputs;
  TextRows stages;
  std::vector<std::pair<std::string, std::string>> objectives;  // metric, "maximize" | "minimize"
  std::string sort_by;
  std::vector<DesignReport> designs;  // ranking order; designs without results last
};

// Fails, naming the file, when the folder holds no readable study.json. A design whose run
// file is missing or damaged is kept, with what could be read and a note saying what not.
dem::Result<StudyReportData> read_study_report_data(const std::filesystem::path& folder);

}  // namespace plowshare::design::report
