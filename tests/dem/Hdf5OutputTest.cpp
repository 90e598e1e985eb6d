#include "dem/Hdf5Output.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "DemTestSupport.h"
#include "dem/RunController.h"

namespace plowshare::dem {
namespace {

std::vector<double> read_doubles(hid_t file, const char* path) {
  const hid_t ds = H5Dopen2(file, path, H5P_DEFAULT);
  if (ds < 0) return {};
  const hid_t space = H5Dget_space(ds);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> v(std::size_t(std::max<hssize_t>(n, 0)));
  if (n > 0) H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(ds);
  return v;
}

std::string read_string_attribute(hid_t file, const char* object, const char* name) {
  const hid_t o = H5Oopen(file, object, H5P_DEFAULT);
  if (o < 0) return "(no object)";
  const hid_t attr = H5Aopen(o, name, H5P_DEFAULT);
  if (attr < 0) {
    H5Oclose(o);
    return "(no attribute)";
  }
  const hid_t type = H5Aget_type(attr);
  std::string s(H5Tget_size(type), '\0');
  H5Aread(attr, type, s.data());
  H5Tclose(type);
  H5Aclose(attr);
  H5Oclose(o);
  return s;
}

std::string read_unit(hid_t file, const char* path) { return read_string_attribute(file, path, "unit"); }

TEST(Hdf5Output, WritesTimeSeriesSnapshotsFinalStateAndXdmf) {
  const auto dir = std::filesystem::temp_directory_path() / "dem_hdf5_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "run.h5").string();
  SimulationSettings s;
  s.materials = {test::test_material()};
  s.walls = {test::floor_plane()};
  s.particles = {test::sphere({0, 0, 0.0015}, 1e-3, {0, 0, -0.2}), test::sphere({0.003, 0, 0.002}, 1e-3)};
  s.time_step_s = 1e-5;
  s.energy_ledger = true;
  Simulation sim = test::make_simulation(s);
  auto out = Hdf5Output::create({path, 4});
  ASSERT_TRUE(out.ok()) << out.error();
  auto run = RunController::create({0.01, 0.001, 0.004, 0.0, ""}).value();
  run.add_observer(out.value().get());
  ASSERT_FALSE(run.run(sim).has_value());
  out.value().reset();  // closes the file

  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const auto t = read_doubles(f, "/timeseries/time");
  ASSERT_EQ(t.size(), 11u);  // step 1, then every 1 ms to 10 ms
  EXPECT_NEAR(t.back(), 0.01, 1e-12);
  EXPECT_EQ(read_unit(f, "/timeseries/time"), "s");
  EXPECT_EQ(read_unit(f, "/timeseries/walls/floor/force"), "N");
  const auto force = read_doubles(f, "/timeseries/walls/floor/force");
  ASSERT_EQ(force.size(), 33u);
  // Rows are (Fx, Fy, Fz); the spheres fall onto the floor: Fz <= 0 on the floor.
  EXPECT_LE(force[force.size() - 1], 0.0);
  // The first sphere is thrown onto the fixed floor: the dashpots take energy, the floor does none.
  const auto damping = read_doubles(f, "/timeseries/energy_ledger/normal_damping");
  ASSERT_EQ(damping.size(), 11u);
  EXPECT_EQ(damping.front(), 0.0);
  EXPECT_GT(damping.back(), 0.0);
  EXPECT_DOUBLE_EQ(damping.back(), sim.energy_ledger().normal_damping_j);
  EXPECT_EQ(read_doubles(f, "/timeseries/energy_ledger/wall_work").back(), 0.0);
  EXPECT_EQ(read_unit(f, "/timeseries/elastic_energy"), "J");
  const auto fin = read_doubles(f, "/final/position");
  ASSERT_EQ(fin.size(), 6u);
  EXPECT_EQ(read_doubles(f, "/snapshots/000002/position"), fin);
  H5Fclose(f);
  std::ifstream x((dir / "run.xdmf").string());
  std::stringstream text;
  text << x.rdbuf();
  EXPECT_NE(text.str().find("run.h5:/snapshots/000002/position"), std::string::npos);
  EXPECT_NE(text.str().find("Polyvertex"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Not the precision asked for but the one the pairs took: the energy ledger sends them to the
// double scalar law.
TEST(Hdf5Output, RecordsThePrecisionTheSpherePairsWereComputedIn) {
  const auto dir = std::filesystem::temp_directory_path() / "dem_hdf5_precision_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "run.h5").string();
  const auto recorded = [&](LawPrecision asked, bool ledger) {
    SimulationSettings s;
    s.materials = {test::test_material()};
    s.walls = {test::floor_plane()};
    s.particles = {test::sphere({0, 0, 0.0015}, 1e-3), test::sphere({0.0025, 0, 0.0015}, 1e-3)};
    s.time_step_s = 1e-5;
    s.models.precision = asked;
    s.energy_ledger = ledger;
    Simulation sim = test::make_simulation(s);
    auto out = Hdf5Output::create({path, 4});
    if (!out.ok()) {
      ADD_FAILURE() << out.error();
      return std::string("(no file)");
    }
    auto run = RunController::create({0.001, 0.001, 0.001, 0.0, ""});
    if (!run.ok()) {
      ADD_FAILURE() << run.error();
      return std::string("(no run)");
    }
    run.value().add_observer(out.value().get());
    EXPECT_FALSE(run.value().run(sim).has_value());
    out.value().reset();
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    std::string value = read_string_attribute(f, "/", "sphere_pair_law_precision");
    H5Fclose(f);
    return value.substr(0, value.find('\0'));
  };
  EXPECT_EQ(recorded(LawPrecision::double_precision, false), "double");
  EXPECT_EQ(recorded(LawPrecision::single, false), "float");
  EXPECT_EQ(recorded(LawPrecision::mixed, false), "mixed");
  EXPECT_EQ(recorded(LawPrecision::single, true), "double");
  std::filesystem::remove_all(dir);
}

// The square [-0.05, 0.05]^2 at z = 0 as two triangles; triangle 1 covers y > x.
MeshWallSettings two_triangle_floor() {
  MeshWallSettings floor;
  floor.name = "floor";
  floor.vertices_m = {{-0.05, -0.05, 0}, {0.05, -0.05, 0}, {0.05, 0.05, 0}, {-0.05, 0.05, 0}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  return floor;
}

// Runs `s` to end_s with samples every 1 ms and snapshots every snapshot_s into `path`, file closed.
void run_into_hdf5(const SimulationSettings& s, const std::string& path, double end_s, double snapshot_s) {
  Simulation sim = test::make_simulation(s);
  auto out = Hdf5Output::create({path, 4});
  ASSERT_TRUE(out.ok()) << out.error();
  auto run = RunController::create({end_s, 0.001, snapshot_s, 0.0, ""}).value();
  run.add_observer(out.value().get());
  ASSERT_FALSE(run.run(sim).has_value());
}

TEST(Hdf5Output, WritesMeshSurfacesAndTheirForceMaps) {
  const auto dir = std::filesystem::temp_directory_path() / "dem_hdf5_mesh_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "run.h5").string();
  // One sphere at rest on a floor of two triangles, at its static overlap: every force
  // evaluation puts its weight on the floor.
  const Material m = test::test_material(0.5, 0.5, 0.0, 1e8);
  const double r = 2e-3, weight = test::sphere_mass(m, r) * 9.81;
  const double delta = test::resting_overlap(test::effective_youngs(m), r, weight);
  SimulationSettings s;
  s.materials = {m};
  s.particles = {test::sphere({0.01, 0.02, r - delta}, r)};
  MeshWallSettings floor = two_triangle_floor();
  floor.face_patch = {0, 1};
  floor.patch_names = {"right", "left"};
  s.meshes = {floor};
  s.time_step_s = 1e-5;
  ASSERT_NO_FATAL_FAILURE(run_into_hdf5(s, path, 0.004, 0.002));

  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_doubles(f, "/meshes/floor/vertices_m").size(), 12u);
  // The sphere sits over triangle 1 (x < y): all of the weight is on it, none on triangle 0.
  for (const char* group : {"/snapshots/000001/meshes/floor", "/final/meshes/floor"}) {
    const auto force = read_doubles(f, (std::string(group) + "/mean_force_n").c_str());
    ASSERT_EQ(force.size(), 6u) << group;
    EXPECT_NEAR(force[2], 0.0, 1e-12 * weight) << group;
    EXPECT_NEAR(force[5] / -weight, 1.0, 1e-3) << group;
    const auto torque = read_doubles(f, (std::string(group) + "/mean_torque_nm").c_str());
    ASSERT_EQ(torque.size(), 6u);
    // r x F about the origin of a downward weight at (0.01, 0.02): (-0.02 W, 0.01 W, 0).
    EXPECT_NEAR(torque[3] / (-0.02 * weight), 1.0, 2e-3) << group;
    EXPECT_NEAR(torque[4] / (0.01 * weight), 1.0, 2e-3) << group;
  }
  H5Fclose(f);
  std::ifstream x((dir / "run.xdmf").string());
  std::stringstream text;
  text << x.rdbuf();
  EXPECT_NE(text.str().find("Grid Name=\"mesh floor\""), std::string::npos);
  EXPECT_NE(text.str().find("run.h5:/snapshots/000001/meshes/floor/mean_force_n"), std::string::npos);
  EXPECT_NE(text.str().find("run.h5:/meshes/floor/patch"), std::string::npos);
  std::filesystem::remove_all(dir);
}

double read_double_attribute(hid_t file, const std::string& object, const char* name) {
  const hid_t g = H5Oopen(file, object.c_str(), H5P_DEFAULT);
  const hid_t attr = H5Aopen(g, name, H5P_DEFAULT);
  double v = -1.0;
  H5Aread(attr, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(attr);
  H5Oclose(g);
  return v;
}

TEST(Hdf5Output, SnapshotForceMapsAreIntervalMeansThatAddUpToTheRun) {
  const auto dir = std::filesystem::temp_directory_path() / "dem_hdf5_mesh_interval_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "run.h5").string();
  // A sphere dropped onto a meshed floor: the load changes from one snapshot interval to the next.
  SimulationSettings s;
  s.materials = {test::test_material(0.5, 0.5, 0.0, 1e8)};
  s.particles = {test::sphere({0.01, 0.02, 2.2e-3}, 2e-3, {0, 0, -0.2})};
  s.meshes = {two_triangle_floor()};
  s.time_step_s = 1e-5;
  ASSERT_NO_FATAL_FAILURE(run_into_hdf5(s, path, 0.02, 0.002));

  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  double evaluations = 0.0, weighted_fz = 0.0;
  std::vector<double> interval_fz;
  for (int k = 0;; ++k) {
    char snapshot[64];
    std::snprintf(snapshot, sizeof snapshot, "/snapshots/%06d", k);
    if (H5Lexists(f, snapshot, H5P_DEFAULT) <= 0) break;
    const std::string group = std::string(snapshot) + "/meshes/floor";
    const double n = read_double_attribute(f, group, "force_evaluations");
    const auto force = read_doubles(f, (group + "/mean_force_n").c_str());
    ASSERT_EQ(force.size(), 6u) << group;
    evaluations += n;
    weighted_fz += n * force[5];
    interval_fz.push_back(force[5]);
  }
  ASSERT_GE(interval_fz.size(), 5u);
  const double run_evaluations = read_double_attribute(f, "/final/meshes/floor", "force_evaluations");
  const auto run_force = read_doubles(f, "/final/meshes/floor/mean_force_n");
  H5Fclose(f);
  // The intervals partition the run: counts and count-weighted means add up to the whole-run map.
  EXPECT_EQ(evaluations, run_evaluations);
  EXPECT_NEAR(weighted_fz / evaluations / run_force[5], 1.0, 1e-12);
  // The impact makes the intervals differ (the floor is pushed down harder while it stops the
  // sphere than once it carries it).
  const auto [lo, hi] = std::minmax_element(interval_fz.begin(), interval_fz.end());
  EXPECT_GT(*hi - *lo, 0.5 * std::abs(run_force[5]));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plowshare::dem

#include "dem/TimeSeriesRecorder.h"

namespace plowshare::dem {
namespace {

TEST(TimeSeriesRecorder, FloorCarriesTheWeightOfASettledPair) {
  SimulationSettings s;
  s.materials = {test::test_material(0.3, 0.5, 0.0, 1e7)};
  s.walls = {test::floor_plane()};
  s.particles = {test::sphere({0, 0, 0.0012}, 1e-3), test::sphere({0.003, 0, 0.0015}, 1e-3)};
  s.time_step_s = 1e-5;
  Simulation sim = test::make_simulation(s);
  TimeSeriesRecorder recorder;
  auto run = RunController::create({0.2, 0.01, 0.0, 0.0, ""}).value();
  run.add_observer(&recorder);
  ASSERT_FALSE(run.run(sim).has_value());
  ASSERT_EQ(recorder.samples().size(), 21u);
  const auto& last = recorder.samples().back();
  EXPECT_NEAR(last.time_s, 0.2, 1e-12);
  const double weight = 2 * test::sphere_mass(s.materials[0], 1e-3) * 9.81;
  // The particles push the floor down with their weight.
  EXPECT_NEAR(last.walls[0].force_n.z / -weight, 1.0, 1e-3);
  EXPECT_EQ(last.wall_contacts, 2u);
}

}  // namespace
}  // namespace plowshare::dem

#include <sys/wait.h>
#include <unistd.h>

namespace plowshare::dem {
namespace {

// A run that dies without closing its file (as under kill -9) leaves everything up to the
// last flush readable.
TEST(Hdf5Output, InterruptedRunLeavesAReadableFile) {
  const auto dir = std::filesystem::temp_directory_path() / "dem_hdf5_interrupted";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "cut.h5").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    SimulationSettings s;
    s.materials = {test::test_material()};
    s.walls = {test::floor_plane()};
    s.particles = {test::sphere({0, 0, 0.002}, 1e-3)};
    s.time_step_s = 1e-5;
    s.threads = 1;
    auto sim = Simulation::create(s);
    auto out = Hdf5Output::create({path, 5});
    if (!sim || !out) _exit(3);
    out.value()->on_start(sim.value());
    for (int k = 1; k <= 11; ++k) {  // flushed after sample 5 and at the snapshot (7)
      sim.value().step();
      out.value()->on_sample(sim.value());
      if (k == 7) out.value()->on_snapshot(sim.value());  // flushes too
    }
    _exit(0);  // no destructors, no close
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_doubles(f, "/timeseries/time").size(), 7u);  // 8 to 11 were buffered
  EXPECT_EQ(read_doubles(f, "/snapshots/000000/position").size(), 3u);
  H5Fclose(f);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plowshare::dem

namespace plowshare::dem {
namespace {

TEST(Hdf5Output, WritesClumpBodiesAndTemplates) {
  const auto dir = std::filesystem::temp_directory_path() / "dem_hdf5_clump_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "clumps.h5").string();
  SimulationSettings s;
  s.materials = {test::test_material()};
  s.walls = {test::floor_plane()};
  s.clump_templates = {corn_starch_clump(3e-3).value()};
  ClumpSpec c;
  c.position_m = {0, 0, 0.004};
  c.orientation = Quaternion::about({0, 0, 1}, 0.5);
  c.velocity_m_s = {0.1, 0, 0};
  s.clumps = {c};
  c.position_m = {0.01, 0, 0.004};
  s.clumps.push_back(c);
  s.particles = {test::sphere({-0.01, 0, 0.002}, 1e-3)};
  s.time_step_s = 1e-5;
  Simulation sim = test::make_simulation(s);
  auto out = Hdf5Output::create({path, 4});
  ASSERT_TRUE(out.ok()) << out.error();
  auto run = RunController::create({0.002, 0.001, 0.001, 0.0, ""}).value();
  run.add_observer(out.value().get());
  ASSERT_FALSE(run.run(sim).has_value());
  out.value().reset();
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const auto q = read_doubles(f, "/final/clumps/orientation");
  ASSERT_EQ(q.size(), 8u);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
  const auto x = read_doubles(f, "/final/clumps/position");
  ASSERT_EQ(x.size(), 6u);
  EXPECT_NEAR(x[0], sim.bodies().position[0].x, 1e-15);
  EXPECT_EQ(read_doubles(f, "/clump_templates/0/member_radius").size(), 11u);
  EXPECT_EQ(read_doubles(f, "/final/position").size(), 3u * 23);  // members as spheres
  EXPECT_EQ(read_unit(f, "/final/clumps/velocity"), "m/s");
  H5Fclose(f);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plowshare::dem
