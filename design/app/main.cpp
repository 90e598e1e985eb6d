// design-study: the plowshare design tool's one command line.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "design/DemScenarioRunner.h"
#include "design/GeometryCommand.h"
#include "design/StudyReportFile.h"
#include "design/StudyRunner.h"

namespace {

int run_command(int argc, char** argv) {
  using namespace plowshare::design;
  CLI::App app{"design-study: design, simulate and rank plowshares for plough mixers"};
  app.set_version_flag("--version", std::string("plowshare ") + PLOWSHARE_VERSION_TEXT);
  app.require_subcommand(0, 1);

  std::string study_path;
  std::string study_out;
  app.add_option("study", study_path, "study file (sweep.toml) to run");
  app.add_option("--out", study_out, "output folder of the study (overrides [study] output_folder)");
  bool study_rerun = false;
  app.add_flag("--rerun", study_rerun, "run every design again, ignoring finished runs in runs/");
  bool study_designs_only = false;
  app.add_flag("--designs-only", study_designs_only, "build, check and write the designs; run nothing");
  std::vector<std::string> study_only;
  app.add_option("--only", study_only,
                 "run only this design (repeatable); the others are reused if finished, else left out");

  GeometryRequest geometry;
  bool list_parameters = false;
  auto* geo = app.add_subcommand("geometry", "build a plowshare design, check it and write it");
  geo->add_option("--preset", geometry.preset, "original | variant1 | variant2")
      ->capture_default_str();
  geo->add_option("--set", geometry.assignments, "override a parameter: name=value (repeatable)");
  geo->add_option("--out", geometry.out, "output mesh: .stl (binary), .obj or .ply (labelled)");
  geo->add_flag("--ascii", geometry.ascii, "write ASCII STL / PLY instead of binary");
  geo->add_flag("--all-presets", geometry.all_presets,
                "write every preset as <name>.stl and <name>.ply into --out-dir");
  geo->add_flag("--mixer", geometry.mixer,
                "write every part of the full mixer (drum, shaft, plowshares of --preset, "
                "scrapers, chopper, hopper) into --out-dir");
  geo->add_option("--out-dir", geometry.out_dir, "folder for --all-presets and --mixer");
  geo->add_flag("--json", geometry.json, "print the metrics and checks as JSON");
  geo->add_flag("--list-parameters", list_parameters,
                "print every parameter with its unit, range and the preset's value");

  std::string inspect_path;
  bool inspect_json = false;
  auto* inspect = app.add_subcommand("inspect", "metrics and validity checks of a mesh file");
  inspect->add_option("mesh", inspect_path, "STL, OBJ or PLY file")->required();
  inspect->add_flag("--json", inspect_json, "print one JSON object instead of a table");

  std::string scenario_path, scenario_out;
  auto* dem = app.add_subcommand("dem", "run a generic DEM scenario (docs/dem-scenario.md)");
  dem->add_option("scenario", scenario_path, "scenario TOML file")->required();
  dem->add_option("--out", scenario_out, "output .h5 file or folder");

  std::string report_folder;
  auto* report = app.add_subcommand("report", "rebuild a study's report.html from the files in its output folder");
  report->add_option("folder", report_folder, "the study's output folder (it holds study.json)")->required();

  CLI11_PARSE(app, argc, argv);

  if (geo->parsed()) {
    if (list_parameters) {
      print_parameter_table(geometry.preset, std::cout);
      return 0;
    }
    return run_geometry_command(geometry, std::cout, std::cerr);
  }
  if (inspect->parsed()) return run_inspect_command(inspect_path, inspect_json, std::cout, std::cerr);
  if (dem->parsed()) return run_dem_scenario_file(scenario_path, scenario_out, std::cout, std::cerr);
  if (report->parsed()) {
    if (const auto error = write_study_report(report_folder)) {
      std::cerr << "design-study report: " << *error << '\n';
      return 2;
    }
    std::cout << "wrote " << (std::filesystem::path(report_folder) / "report.html").string() << '\n';
    return 0;
  }
  if (!study_path.empty()) {
    StudyRunOptions options;
    options.output_override = study_out;
    options.rerun = study_rerun;
    options.designs_only = study_designs_only;
    options.only = study_only;
    return run_study(study_path, options, std::cout, std::cerr);
  }
  std::cout << app.help();
  return 2;
}

}  // namespace

// Exit codes: 0 done, 1 a run failed (or writing its results did), 2 refused input, 3 an
// invalid mesh. Nothing a user gives ends in an uncaught exception.
int main(int argc, char** argv) {
  // Progress lines reach a pipe or a log as they are written, so a kill loses none of them.
  std::cout << std::unitbuf;
  try {
    return run_command(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "design-study: out of memory (a study or scenario larger than this machine holds: fewer or "
                 "larger grains)\n";
  } catch (const std::exception& e) {  // filesystem errors too: their text names the paths
    std::cerr << "design-study: " << e.what() << '\n';
  }
  return 1;
}
