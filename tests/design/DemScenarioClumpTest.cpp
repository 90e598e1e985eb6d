// Clumps in a DEM scenario: templates (the paper's corn starch grain or an explicit member
// list), explicit clumps and inserts of clumps; bad input names file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "design/DemScenario.h"
#include "design/DemScenarioRunner.h"

namespace plowshare::design {
namespace {

namespace fs = std::filesystem;

const char* kClumps = R"(
[simulation]
duration_s = 0.01
time_step_s = 2e-5

[[material]]
name = "starch"
youngs_modulus_pa = 1.2e5
density_kg_m3 = 1450
restitution = 0.3
friction = 0.85
rolling_resistance = 0.2

[[clump_template]]
name = "grain"
material = "starch"
shape = "corn_starch"
largest_extent_m = 0.004

[[clump_template]]
name = "pair"
material = "starch"
spheres = [ { centre_m = [-0.001, 0, 0], radius_m = 0.0015 }, { centre_m = [0.001, 0, 0], radius_m = 0.001 } ]

[[clump]]
clump_template = "pair"
position_m = [0.0, 0.0, 0.05]
orientation_wxyz = [1, 0, 0, 1]
angular_velocity_rad_s = [0, 0, 10]

[[insert]]
kind = "hcp"
clump_template = "grain"
region = { shape = "box", min_m = [-0.02, -0.02, 0.0], max_m = [0.02, 0.02, 0.012] }
seed = 5

[[insert]]
kind = "random"
clump_template = "grain"
region = { shape = "box", min_m = [-0.02, -0.02, 0.015], max_m = [0.02, 0.02, 0.04] }
count = 30

[[wall]]
name = "box"
material = "starch"
kind = "box"
min_m = [-0.03, -0.03, -0.001]
max_m = [0.03, 0.03, 0.1]

[output]
file = "clumps.h5"
)";

TEST(DemScenarioClump, TemplatesClumpsAndInsertsOfClumps) {
  auto parsed = parse_dem_scenario(kClumps, "clumps.toml", "");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  const auto& sim = parsed->simulation;
  ASSERT_EQ(sim.clump_templates.size(), 2u);
  EXPECT_EQ(sim.clump_templates[0].members.size(), 11u);
  EXPECT_EQ(sim.clump_templates[1].members.size(), 2u);
  ASSERT_EQ(sim.clumps.size(), 1u);
  EXPECT_EQ(sim.clumps[0].template_index, 1u);
  EXPECT_NEAR(sim.clumps[0].orientation.z, std::sqrt(0.5), 1e-15);
  ASSERT_EQ(parsed->clump_lattice_fills.size(), 1u);
  ASSERT_EQ(parsed->clump_random_fills.size(), 1u);
  EXPECT_EQ(parsed->clump_random_fills[0].fill.target_count, 30u);

  const fs::path dir = fs::temp_directory_path() / "plowshare-dem-clumps";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "clumps.toml") << kClumps;
  std::ostringstream log;
  EXPECT_EQ(run_dem_scenario_file((dir / "clumps.toml").string(), dir.string(), log), 0) << log.str();
  EXPECT_NE(log.str().find("clumps)"), std::string::npos) << log.str();
  EXPECT_TRUE(fs::exists(dir / "clumps.h5"));
}

// The scenario with `from` replaced by `to`: its error, with "LINE" standing for the line of
// the replacement.
std::string refusal(const std::string& from, const std::string& to) {
  std::string text = kClumps;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  const auto line = 1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n');
  text.replace(at, from.size(), to);
  auto parsed = parse_dem_scenario(text, "clumps.toml", "");
  EXPECT_FALSE(parsed.ok());
  std::string e = parsed.ok() ? std::string() : parsed.error();
  const std::string where = "clumps.toml:" + std::to_string(line) + ":";
  if (e.rfind(where, 0) == 0) e.replace(0, where.size(), "clumps.toml:LINE:");
  return e;
}

TEST(DemScenarioClump, BadClumpInputNamesTheLineAndKey) {
  std::string e = refusal("largest_extent_m = 0.004", "largest_extent_m = -1");
  EXPECT_NE(e.find("clumps.toml:LINE: clump_template[0].largest_extent_m: must be > 0"), std::string::npos) << e;
  e = refusal("shape = \"corn_starch\"", "shape = \"bean\"");
  EXPECT_NE(e.find("clumps.toml:LINE: clump_template[0].shape: must be"), std::string::npos) << e;
  e = refusal("radius_m = 0.0015", "radius = 0.0015");
  EXPECT_NE(e.find("clump_template[1].spheres[0].radius: unknown key"), std::string::npos) << e;
  e = refusal("clump_template = \"pair\"", "clump_template = \"bean\"");
  EXPECT_NE(e.find("clumps.toml:LINE: clump[0].clump_template: unknown clump template 'bean'"), std::string::npos) << e;
  e = refusal("orientation_wxyz = [1, 0, 0, 1]", "orientation_wxyz = [0, 0, 0]");
  EXPECT_NE(e.find("clumps.toml:LINE: clump[0].orientation_wxyz: must be a quaternion"), std::string::npos) << e;
  e = refusal("count = 30", "count = 30\nspacing_m = 0.01");
  EXPECT_NE(e.find("insert[1].spacing_m: unknown key"), std::string::npos) << e;
  e = refusal("seed = 5", "seed = 5\nspacing_m = 0.001");
  EXPECT_NE(e.find("insert[0].spacing_m: must be at least the clump's bounding diameter"), std::string::npos) << e;
}

}  // namespace
}  // namespace plowshare::design
