// [[mesh]] in a DEM scenario: a mesh file becomes a rotating mesh wall, and its loads reach
// the output; a missing or broken file is refused with file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "design/DemScenario.h"
#include "design/DemScenarioRunner.h"
#include "geometry/MeshIO.h"
#include "geometry/Primitives.h"

namespace plowshare::design {
namespace {

namespace fs = std::filesystem;

const char* kScenario = R"(
[simulation]
duration_s = 0.02
time_step_s = 1e-5

[[material]]
name = "soda"
youngs_modulus_pa = 5.2e5
density_kg_m3 = 2200
restitution = 0.5
friction = 0.5

[[template]]
name = "grain"
material = "soda"
radius_m = 0.002

[[particle]]
template = "grain"
position_m = [0.01, 0.0, 0.0025]
velocity_m_s = [0.0, 0.0, -0.2]

[[mesh]]
name = "paddle"
material = "soda"
file = "paddle.stl"
rotation = { origin_m = [0, 0, 0.02], axis = [0, 1, 0], omega_rad_s = 5.0 }

[output]
file = "paddle.h5"
sample_every_s = 0.001
)";

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / "plowshare-dem-mesh" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(DemScenarioMesh, MeshFileBecomesARotatingMeshWall) {
  const fs::path dir = scratch();
  // A plate below the sphere, 20 mm from the axis.
  geometry::write_mesh(geometry::make_box_mesh({0.0, 0.0, -0.001}, {0.06, 0.03, 0.002}, 0.01), dir / "paddle.stl");
  std::ofstream(dir / "paddle.toml") << kScenario;
  std::ifstream in(dir / "paddle.toml");
  std::stringstream text;
  text << in.rdbuf();
  auto parsed = parse_dem_scenario(text.str(), (dir / "paddle.toml").string(), "");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  ASSERT_EQ(parsed->simulation.meshes.size(), 1u);
  EXPECT_EQ(parsed->simulation.meshes[0].triangles.size(), 2u * (6 * 3 + 6 * 1 + 3 * 1) * 2);
  EXPECT_TRUE(parsed->simulation.meshes[0].rotation.has_value());
  std::ostringstream log;
  EXPECT_EQ(run_dem_scenario_file((dir / "paddle.toml").string(), dir.string(), log), 0) << log.str();
  EXPECT_TRUE(fs::exists(dir / "paddle.h5"));
}

TEST(DemScenarioMesh, MissingOrOpenMeshFileIsRefusedWithTheLine) {
  const fs::path dir = scratch();
  auto parsed = parse_dem_scenario(kScenario, (dir / "case.toml").string(), "");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().find("case.toml:"), std::string::npos) << parsed.error();
  EXPECT_NE(parsed.error().find("mesh[0].file"), std::string::npos) << parsed.error();
  EXPECT_NE(parsed.error().find("no such file"), std::string::npos) << parsed.error();
  geometry::TriangleMesh open = geometry::make_box_mesh({0, 0, 0}, {0.01, 0.01, 0.01}, 0.01);
  open.triangles.pop_back();
  open.face_patch.pop_back();
  geometry::write_mesh(open, dir / "paddle.stl");
  parsed = parse_dem_scenario(kScenario, (dir / "case.toml").string(), "");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().find("open:"), std::string::npos) << parsed.error();
}

}  // namespace
}  // namespace plowshare::design

namespace plowshare::design {
namespace {

TEST(DemScenarioMesh, PeerDataFileGivesTheExactParticles) {
  const fs::path dir = scratch();
  std::ofstream(dir / "peer.data") << "LIGGGHTS data file\n\n2 atoms\n1 atom types\n\n"
                                      "-1 1 xlo xhi\n-1 1 ylo yhi\n-1 1 zlo zhi\n\nAtoms\n\n"
                                      "2 1 0.004 2200 0.02 0.0 0.01\n1 1 0.004 2200 0.01 0.0 0.01\n";
  std::string text = kScenario;
  text.replace(text.find("[[mesh]]"), text.find("[output]") - text.find("[[mesh]]"),
               "[[insert]]\nkind = \"lammps_data\"\ntemplate = \"grain\"\nfile = \"peer.data\"\n\n");
  auto parsed = parse_dem_scenario(text, (dir / "case.toml").string(), "");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  ASSERT_EQ(parsed->simulation.particles.size(), 3u);  // the explicit one and the file's two
  EXPECT_DOUBLE_EQ(parsed->simulation.particles[1].position_m.x, 0.01);  // id order
  text.replace(text.find("peer.data"), 9, "nothing.data");
  parsed = parse_dem_scenario(text, (dir / "case.toml").string(), "");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().find("insert[0].file"), std::string::npos) << parsed.error();
}

TEST(DemScenarioMesh, PeerPairHistoriesMapAtomIdsToParticleIds) {
  const fs::path dir = scratch();
  std::ofstream(dir / "peer.data") << "LIGGGHTS data file\n\n3 atoms\n1 atom types\n\n"
                                      "-1 1 xlo xhi\n-1 1 ylo yhi\n-1 1 zlo zhi\n\nAtoms\n\n"
                                      "20 1 0.004 2200 0.02 0.0 0.01\n10 1 0.004 2200 0.0165 0.0 0.01\n"
                                      "30 1 0.004 2200 0.03 0.0 0.01\n";
  // Atom 20 (after the explicit particle: id 2) relative to atom 10 (id 1); then 30 and 20.
  std::ofstream(dir / "pairs.txt") << "ITEM: TIMESTEP\n6000\nITEM: NUMBER OF ENTRIES\n2\n"
                                      "ITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
                                      "ITEM: ENTRIES c_h[1] c_h[2] c_h[3] c_h[4] c_h[5] c_h[6]\n"
                                      "20 10 0 0 0 1e-7\n20 30 0 0 2e-7 0\n";
  std::string text = kScenario;
  text.replace(text.find("[[mesh]]"), text.find("[output]") - text.find("[[mesh]]"),
               "[[insert]]\nkind = \"lammps_data\"\ntemplate = \"grain\"\nfile = \"peer.data\"\n"
               "pair_histories = \"pairs.txt\"\n\n");
  auto parsed = parse_dem_scenario(text, (dir / "case.toml").string(), "");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  const auto& c = parsed->initial_contacts;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].low_id, 1u);  // atom 10
  EXPECT_EQ(c[0].high_id, 2u);  // atom 20
  EXPECT_DOUBLE_EQ(c[0].state.tangential_m.z, -1e-7);  // given from 20 to 10: flipped
  EXPECT_EQ(c[1].low_id, 2u);
  EXPECT_EQ(c[1].high_id, 3u);
  EXPECT_DOUBLE_EQ(c[1].state.tangential_m.y, 2e-7);
  std::ofstream(dir / "pairs.txt", std::ios::app) << "ITEM: NUMBER OF ENTRIES\n1\nITEM: ENTRIES a b c d e f\n"
                                                      "20 99 0 0 0 0\n";
  parsed = parse_dem_scenario(text, (dir / "case.toml").string(), "");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().find("insert[0].pair_histories"), std::string::npos) << parsed.error();
  EXPECT_NE(parsed.error().find("atom 99 is not in the data file"), std::string::npos) << parsed.error();
}

}  // namespace
}  // namespace plowshare::design

namespace plowshare::design {
namespace {

TEST(DemScenarioMesh, MotionPhasesParseAndBadOnesNameTheLineAndKey) {
  const fs::path dir = scratch();
  geometry::write_mesh(geometry::make_box_mesh({0.0, 0.0, -0.001}, {0.06, 0.03, 0.002}, 0.01), dir / "paddle.stl");
  std::string text = kScenario;
  const std::string rotation_line =
      "rotation = { origin_m = [0, 0, 0.02], axis = [0, 1, 0], omega_rad_s = 5.0 }\n";
  text.replace(text.find(rotation_line), rotation_line.size(),
               "\n[[mesh.motion]]\nkind = \"translation\"\ndirection = [0, 0, -1]\nspeed_m_s = 0.01\n"
               "end_time_s = 0.005\n"
               "\n[[mesh.motion]]\nkind = \"rotation\"\naxis_point_m = [0, 0, 0]\naxis = [0, 0, 1]\n"
               "omega_rad_s = 3.0\nramp_time_s = 0.01\nstart_time_s = 0.005\n"
               "\n[[mesh.motion]]\nkind = \"servo\"\ndirection = [0, 0, -1]\ntarget_force_n = 2.0\n"
               "gain_m_s_per_n = 0.01\nmax_speed_m_s = 0.02\nstart_time_s = 0.01\n\n");
  std::ofstream(dir / "moving.toml") << text;
  auto parsed = parse_dem_scenario(text, (dir / "moving.toml").string(), "");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  const auto& phases = parsed->simulation.meshes[0].motion;
  ASSERT_EQ(phases.size(), 3u);
  EXPECT_EQ(phases[0].kind, dem::MotionPhase::Kind::translation);
  EXPECT_DOUBLE_EQ(phases[0].end_time_s, 0.005);
  EXPECT_DOUBLE_EQ(phases[1].final_speed, 3.0);
  EXPECT_DOUBLE_EQ(phases[2].target_force_n, 2.0);
  std::ostringstream log;
  EXPECT_EQ(run_dem_scenario_file((dir / "moving.toml").string(), dir.string(), log), 0) << log.str();

  std::string bad = text;
  bad.replace(bad.find("\"servo\""), 7, "\"wobble\"");
  parsed = parse_dem_scenario(bad, (dir / "case.toml").string(), "");
  ASSERT_FALSE(parsed.ok());
  const auto line = 1 + std::count(bad.begin(), bad.begin() + bad.find("\"wobble\""), '\n');
  EXPECT_NE(parsed.error().find("case.toml:" + std::to_string(line) + ": mesh[0].motion[2].kind: must be"),
            std::string::npos)
      << parsed.error();
  bad = text;
  bad.replace(bad.find("speed_m_s = 0.01"), 16, "speed = 0.01");
  parsed = parse_dem_scenario(bad, (dir / "case.toml").string(), "");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().find("mesh[0].motion[0].speed: unknown key"), std::string::npos) << parsed.error();
  bad = text;
  bad.insert(bad.find("\n[[mesh.motion]]"), "\nrotation = { origin_m = [0, 0, 0], axis = [0, 1, 0], omega_rad_s = 1.0 }");
  parsed = parse_dem_scenario(bad, (dir / "case.toml").string(), "");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().find("mesh[0].motion: give either rotation or motion"), std::string::npos)
      << parsed.error();
}

}  // namespace
}  // namespace plowshare::design
