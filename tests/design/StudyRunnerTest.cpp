// The study command end to end, on the stages that exist: every design built, checked and
// written, study.json written atomically, and the simulation stage reported as not run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "design/StudyRunner.h"
#include "geometry/MeshIO.h"
#include "geometry/Primitives.h"

using namespace plowshare::design;
namespace fs = std::filesystem;

TEST(StudyRunner, WritesEveryDesignAndTheResolvedStudy) {
  const fs::path dir = fs::temp_directory_path() / "plowshare-study-runner";
  fs::remove_all(dir);
  fs::create_directories(dir);
  plowshare::geometry::write_mesh(
      plowshare::geometry::make_box_mesh({0.2, 0.0, 0.0}, {0.05, 0.2, 0.01}, 0.01), dir / "paddle.stl");
  std::ofstream(dir / "study.toml") << R"(
[study]
name = "tiny"
output_folder = "results"
[material]
library = "corn_starch"
[[design]]
preset = "variant2"
set = { sweep_angle_deg = 30 }
[[design]]
mesh = "paddle.stl"
[[family]]
name = "v1"
preset = "variant1"
vary = { tilt_deg = [25, 35] }
)";
  std::ostringstream out, err;
  const int code = run_study(dir / "study.toml", {}, out, err);
  EXPECT_EQ(code, 4) << err.str();  // stopped before the simulations, and says so
  EXPECT_NE(out.str().find("simulation stage: not available"), std::string::npos);
  for (const char* name : {"variant2", "paddle", "v1_tilt_deg_25", "v1_tilt_deg_35"}) {
    EXPECT_TRUE(fs::exists(dir / "results" / "designs" / (std::string(name) + ".stl"))) << name;
    EXPECT_TRUE(fs::exists(dir / "results" / "designs" / (std::string(name) + ".ply"))) << name;
  }
  std::ifstream in(dir / "results" / "study.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["material"]["name"], "corn_starch");
  ASSERT_EQ(j["designs"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["designs"][0]["parameters"]["sweep_angle_deg"].get<double>(), 30.0);
  EXPECT_TRUE(j["designs"][1]["geometry"]["checks"]["valid_solid"].get<bool>());
  EXPECT_EQ(j["stages"]["ranking"], "not run");
  for (const auto& e : fs::directory_iterator(dir / "results")) {
    EXPECT_EQ(e.path().string().find(".partial-"), std::string::npos);
  }
  // --out replaces the study's folder; a bad study is refused with exit 2.
  StudyRunOptions options;
  options.output_override = dir / "elsewhere";
  EXPECT_EQ(run_study(dir / "study.toml", options, out, err), 4);
  EXPECT_TRUE(fs::exists(dir / "elsewhere" / "study.json"));
  std::ofstream(dir / "bad.toml") << "[material]\nlibrary = \"baking_soda\"\n";
  std::ostringstream bad;
  EXPECT_EQ(run_study(dir / "bad.toml", {}, out, bad), 2);
  EXPECT_NE(bad.str().find("bad.toml"), std::string::npos);
}
