// The report drawn from a study's folder: every design's row and figures from what study.json
// and the run files hold; a design without results, a missing run file and a folder that is no
// study's are each said, not a crash.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../../support/SmallCases.h"
#include "dem/Hdf5Tables.h"
#include "design/StudyReportFile.h"
#include "design/report/StudyReportHtml.h"

using namespace plowshare::design;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path empty_folder(const char* name) {
  const fs::path dir = plowshare::test::fresh_folder(name);
  fs::create_directories(dir / "runs");
  return dir;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

plowshare::dem::Hdf5Dataset real(const char* name, std::vector<double> v, std::size_t columns = 1) {
  return {name, std::string(1, '1'), columns, std::move(v), {}};
}

// A run file with two revolutions of a cosine load and a force map of two triangles.
void write_run_file(const fs::path& h5, double moment_scale) {
  const hid_t f = H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Fclose(f);
  const double omega = 18.8496, period = 2.0 * std::numbers::pi / omega;
  std::vector<double> t, a, m, l;
  for (double s = 0.0; s < 0.5 + 2.0 * period + 0.01; s += 0.001) {
    t.push_back(s);
    a.push_back(omega * s);
    m.push_back(moment_scale * (1.0 - std::cos(omega * (s - 0.5))));
    l.push_back(2.0 * m.back());
  }
  namespace dem = plowshare::dem;
  ASSERT_FALSE(dem::append_hdf5_group(h5.string(), "/metrics/load_history",
                                      {real("time_s", t), real("rod_angle_rad", a), real("moment_nm", m),
                                       real("lateral_force_n", l)}));
  std::vector<dem::Hdf5Dataset> revs;
  for (const char* c : {"moment_max_nm", "lateral_force_max_n", "moment_at_bottom_nm", "lateral_force_at_bottom_n",
                        "force_per_moment_at_bottom_1_m"})
    revs.push_back(real(c, {2.0 * moment_scale, 2.0 * moment_scale}));
  revs.push_back(real("start_time_s", {0.5, 0.5 + period}));
  revs.push_back(real("end_time_s", {0.5 + period, 0.5 + 2.0 * period}));
  ASSERT_FALSE(dem::append_hdf5_group(h5.string(), "/metrics/revolutions", revs));
  dem::Hdf5Dataset triangles;
  triangles.name = "triangles";
  triangles.columns = 3;
  triangles.index = {0, 1, 2, 0, 2, 3};
  ASSERT_FALSE(dem::append_hdf5_group(
      h5.string(), "/force_map",
      {real("vertices_m", {0.2, -0.1, 0, 0.2, 0.1, 0, 0.3, 0.1, 0, 0.3, -0.1, 0}, 3), triangles,
       real("mean_force_magnitude_n", {3.0, 5.0})}));
}

json design_entry(const std::string& name, double moment, int rank) {
  json metric = [](double mean, double sd) { return json{{"mean", mean}, {"standard_deviation", sd}, {"count", 2}}; }(moment, 0.1 * moment);
  return {{"name", name},
          {"source", std::string("preset ").append(name)},
          {"geometry", {{"working_area_m2", 0.0175}, {"axial_width_m", 0.2534}, {"face_count", 2}}},
          {"pareto_rank", rank},
          {"promoted", rank == 1},
          {"simulation",
           {{"run_h5", std::string("runs/").append(name).append(".h5")},
            {"grains", 425},
            {"spheres", 425},
            {"metrics",
             {{"revolutions", 2},
              {"moment_max_nm", metric},
              {"lateral_force_at_bottom_n", {{"mean", 2.0 * moment}, {"standard_deviation", 1.0}, {"count", 2}}},
              {"axial_displacement_per_pass_m", 0.0123}}},
            {"patch_forces", json::array({{{"patch", "left_face"}, {"mean_force_n", {0.0, 4.0, 9.0}},
                                          {"mean_force_magnitude_n", 9.85}}})}}}};
}

// A study of three designs: "wide" and "narrow" simulated (wide ranked first), "later" not run.
fs::path study_folder(const char* name) {
  const fs::path dir = empty_folder(name);
  write_run_file(dir / "runs" / "wide.h5", 80.0);
  write_run_file(dir / "runs" / "narrow.h5", 60.0);
  json study = {{"name", "synthetic"},
                {"material", {{"name", "baking_soda"}, {"shape", "sphere"}, {"density_kg_m3", 2200.0}}},
                {"ranking",
                 {{"objectives", json::array({{{"metric", "lateral_force_at_bottom_n"}, {"goal", "maximize"}},
                                              {{"metric", "moment_max_nm"}, {"goal", "minimize"}}})},
                  {"sort_by", "moment_max_nm"}}},
                {"stages", {{"simulation", "done"}, {"full_mixer", {{"status", "pending"}}}}},
                {"designs", json::array({design_entry("narrow", 60.0, 2), design_entry("wide", 80.0, 1),
                                         {{"name", "later"}, {"simulation", "not run (not among --only)"}}})}};
  std::ofstream(dir / "study.json") << study.dump(2);
  std::ofstream(dir / "ranking.csv") << "design,pareto_rank\nwide,1\nnarrow,2\n";
  return dir;
}

}  // namespace

TEST(StudyReport, EveryDesignHasItsRowAndFiguresInRankingOrder) {
  const fs::path dir = study_folder("plowshare-report-synthetic");
  ASSERT_FALSE(write_study_report(dir));
  const std::string html = plowshare::test::file_text(dir / "report.html");
  // Rows in ranking order, the design without results last, with why.
  const auto wide = html.find("<tr data-design=\"wide\">"), narrow = html.find("<tr data-design=\"narrow\">"),
             later = html.find("<tr data-design=\"later\">");
  ASSERT_NE(wide, std::string::npos);
  ASSERT_NE(narrow, std::string::npos);
  ASSERT_NE(later, std::string::npos);
  EXPECT_LT(wide, narrow);
  EXPECT_LT(narrow, later);
  EXPECT_NE(html.find("not run (not among --only)"), std::string::npos);
  // Three significant digits with the spread to the same digit: 80.0 +- 8.0 and 160 +- 1.
  EXPECT_NE(html.find("<td>80.0 \u00b1 8.0</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>160 \u00b1 1</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>12.3</td>"), std::string::npos) << "axial displacement per pass in mm";
  // Pareto plot, the comparison (2), and per simulated design two curves, the force map and
  // the patch bars: 3 + 2 x 4 pictures.
  EXPECT_EQ(count_of(html, "<svg "), 11u);
  EXPECT_EQ(count_of(html, "<section class=\"design\""), 3u);
  // Each simulated design's revolution table: two rows.
  EXPECT_EQ(count_of(html, "<table class=\"revolutions\">"), 2u);
  // Both force-map triangles face the viewer from ahead (normal along -z): 2 per design.
  EXPECT_EQ(count_of(html, "<polygon"), 4u);
  // Self-contained: no script, no address outside the file.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);
  for (const char* bad : {">nan", "\"nan", "-nan", "inf<"}) EXPECT_EQ(html.find(bad), std::string::npos) << bad;
}

TEST(StudyReport, AMissingRunFileIsSaidInItsSection) {
  const fs::path dir = study_folder("plowshare-report-missing-run");
  fs::remove(dir / "runs" / "narrow.h5");
  ASSERT_FALSE(write_study_report(dir));
  const std::string html = plowshare::test::file_text(dir / "report.html");
  EXPECT_NE(html.find("narrow.h5 is missing"), std::string::npos);
  EXPECT_EQ(count_of(html, "<table class=\"revolutions\">"), 1u);
}

TEST(StudyReport, AFolderWithoutAStudyIsRefusedByName) {
  const fs::path dir = empty_folder("plowshare-report-no-study");
  auto error = write_study_report(dir);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("study.json"), std::string::npos) << *error;
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  std::ofstream(dir / "study.json") << "{\"designs\": 3";
  error = write_study_report(dir);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("not valid JSON"), std::string::npos) << *error;
  std::ofstream(dir / "study.json") << "{\"designs\": [{\"name\": 7, \"pareto_rank\": \"x\"}]}";
  error = write_study_report(dir);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("unexpected type"), std::string::npos) << *error;
}
