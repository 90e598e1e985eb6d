// A run continued from a checkpoint goes on in the same HDF5 file and with its observers'
// measurements as if it had never stopped: the file and the observers' sums equal those of an
// uninterrupted run bit for bit.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/Hdf5Reading.h"
#include "DemTestSupport.h"
#include "dem/Checkpoint.h"
#include "dem/Hdf5Output.h"
#include "dem/InflowSource.h"
#include "dem/RandomFill.h"
#include "dem/RunController.h"

namespace plowshare::dem {
namespace {

namespace fs = std::filesystem;

using plowshare::test::h5_has;
using plowshare::test::read_h5_doubles;

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Three spheres dropped onto a floor of two triangles: loads, contacts and force maps change
// through the run.
SimulationSettings drop_on_meshed_floor() {
  SimulationSettings s;
  s.materials = {test::test_material(0.5, 0.5, 0.0, 1e8)};
  s.particles = {test::sphere({0.01, 0.02, 2.2e-3}, 2e-3, {0, 0, -0.2}),
                 test::sphere({-0.02, -0.01, 4e-3}, 2e-3, {0.05, 0, -0.4}),
                 test::sphere({0.0, 0.0, 8e-3}, 2.5e-3, {0, 0.1, 0})};
  MeshWallSettings floor;
  floor.name = "floor";
  floor.vertices_m = {{-0.05, -0.05, 0}, {0.05, -0.05, 0}, {0.05, 0.05, 0}, {-0.05, 0.05, 0}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.meshes = {floor};
  s.time_step_s = 1e-5;
  return s;
}

// An observer with a state of its own: the number of steps and the sum of the kinetic energy
// over them.
class EnergyTally : public Observer {
 public:
  void on_step(const Simulation& sim) override {
    ++steps;
    energy_sum_j += sim.energies().translational_j;
  }
  void on_checkpoint(const Simulation&, StateWriter& out) override {
    out.put(steps);
    out.put(energy_sum_j);
  }
  ErrorText on_restart(const Simulation&, StateReader& in) override {
    in.get(steps);
    in.get(energy_sum_j);
    return in.at_end() ? ErrorText{} : ErrorText{"energy tally: damaged state"};
  }
  std::uint64_t steps = 0;
  double energy_sum_j = 0.0;
};

constexpr double kEnd = 0.02, kCut = 0.013;  // checkpoints due at 5, 10 and 15 ms

RunSchedule schedule(double end_s, const fs::path& checkpoint) {
  return {end_s, 0.001, 0.002, 0.005, checkpoint.string()};
}

TEST(RunContinuation, HdfFileAndObserversContinueAsIfTheRunHadNeverStopped) {
  const fs::path root = fs::temp_directory_path() / "dem_run_continuation";
  fs::remove_all(root);
  fs::create_directories(root / "whole");
  fs::create_directories(root / "cut");
  const fs::path whole = root / "whole" / "run.h5", cut = root / "cut" / "run.h5";

  EnergyTally whole_tally;
  {
    Simulation sim = test::make_simulation(drop_on_meshed_floor());
    auto out = Hdf5Output::create({whole.string(), 4});
    ASSERT_TRUE(out.ok()) << out.error();
    auto run = RunController::create(schedule(kEnd, root / "whole" / "run.checkpoint")).value();
    run.add_observer(out.value().get());
    run.add_observer(&whole_tally);
    ASSERT_FALSE(run.run(sim).has_value());
  }
  // The interrupted run: it stops at 13 ms, after its checkpoint (due at 10 ms), having written
  // rows, a snapshot and a final state after it, and a caller has appended a group of its own.
  const fs::path checkpoint = root / "cut" / "run.checkpoint";
  {
    Simulation sim = test::make_simulation(drop_on_meshed_floor());
    auto out = Hdf5Output::create({cut.string(), 4});
    ASSERT_TRUE(out.ok()) << out.error();
    EnergyTally tally;
    auto run = RunController::create(schedule(kCut, checkpoint)).value();
    run.add_observer(out.value().get());
    run.add_observer(&tally);
    ASSERT_FALSE(run.run(sim).has_value());
  }
  {
    const hid_t f = H5Fopen(cut.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t g = H5Gcreate2(f, "/metrics", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(g);
    H5Fclose(f);
  }
  ASSERT_TRUE(h5_has(cut, "/final"));
  ASSERT_TRUE(h5_has(cut, "/snapshots/000006"));  // 13 ms, the interrupted run's last state
  EnergyTally tally;
  {
    Simulation sim = test::make_simulation(drop_on_meshed_floor());
    Hdf5OutputSettings hs{cut.string(), 4};
    hs.continue_existing = true;
    auto out = Hdf5Output::create(hs);
    ASSERT_TRUE(out.ok()) << out.error();
    auto run = RunController::create(schedule(kEnd, checkpoint)).value();
    run.add_observer(out.value().get());
    run.add_observer(&tally);
    ASSERT_FALSE(run.continue_from(checkpoint.string(), sim).has_value());
    // Due at 10 ms, written at the first rebuild of the neighbour list from then on.
    EXPECT_GE(sim.step_count(), 1000u);
    EXPECT_LT(sim.step_count(), 1300u);
    ASSERT_FALSE(run.run(sim).has_value());
    EXPECT_TRUE(out.value()->error().empty()) << out.value()->error();
  }

  EXPECT_EQ(tally.steps, whole_tally.steps);
  EXPECT_EQ(tally.energy_sum_j, whole_tally.energy_sum_j);
  EXPECT_FALSE(h5_has(cut, "/metrics"));
  for (const char* series : {"/timeseries/time", "/timeseries/kinetic_energy", "/timeseries/particle_contacts",
                             "/timeseries/meshes/floor/force", "/timeseries/meshes/floor/torque",
                             "/timeseries/meshes/floor/contacts"}) {
    const auto a = read_h5_doubles(whole, series), b = read_h5_doubles(cut, series);
    const bool vector = std::string(series).ends_with("force") || std::string(series).ends_with("torque");
    EXPECT_EQ(a.size(), 21u * (vector ? 3u : 1u)) << series;  // samples at the first step and every 1 ms
    EXPECT_EQ(a, b) << series;
  }
  // Snapshots every 2 ms from 2 to 20 ms (10), then the final state; the force maps of the
  // snapshots after the checkpoint and of the whole run match too.
  EXPECT_TRUE(h5_has(cut, "/snapshots/000009"));
  EXPECT_FALSE(h5_has(cut, "/snapshots/000010"));
  for (const char* data : {"/snapshots/000005/position", "/snapshots/000006/meshes/floor/mean_force_n",
                           "/snapshots/000009/velocity", "/final/position", "/final/meshes/floor/mean_force_n",
                           "/final/meshes/floor/mean_torque_nm"}) {
    const auto a = read_h5_doubles(whole, data), b = read_h5_doubles(cut, data);
    EXPECT_FALSE(a.empty()) << data;
    EXPECT_EQ(a, b) << data;
  }
  const auto force = read_h5_doubles(whole, "/final/meshes/floor/mean_force_n");
  EXPECT_LT(force[2] + force[5], 0.0);  // the spheres push the floor down
  EXPECT_EQ(text_of(root / "whole" / "run.xdmf"), text_of(root / "cut" / "run.xdmf"));
  fs::remove_all(root);
}

TEST(RunContinuation, RefusesACheckpointOfOtherObserversOrAFileNotReopened) {
  const fs::path root = fs::temp_directory_path() / "dem_run_continuation_refused";
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path checkpoint = root / "run.checkpoint", h5 = root / "run.h5";
  {
    Simulation sim = test::make_simulation(drop_on_meshed_floor());
    auto out = Hdf5Output::create({h5.string(), 4});
    EnergyTally tally;
    auto run = RunController::create(schedule(0.0125, checkpoint)).value();
    run.add_observer(out.value().get());
    run.add_observer(&tally);
    ASSERT_FALSE(run.run(sim).has_value());
  }
  std::uint64_t written_at = 0;
  {
    // One observer where the checkpoint holds two.
    Simulation sim = test::make_simulation(drop_on_meshed_floor());
    EnergyTally tally;
    auto run = RunController::create(schedule(kEnd, checkpoint)).value();
    run.add_observer(&tally);
    ASSERT_FALSE(run.continue_from(checkpoint.string(), sim).has_value());
    written_at = sim.step_count();
    EXPECT_GE(written_at, 1000u);  // due at 10 ms, at the latest forced at 15 ms
    const auto e = run.run(sim);
    ASSERT_TRUE(e.has_value());
    EXPECT_NE(e->find("holds the states of 2 observers, this run has 1"), std::string::npos) << *e;
    EXPECT_EQ(sim.step_count(), written_at);  // no step taken
  }
  {
    // The output was created afresh, not reopened: it refuses to continue.
    Simulation sim = test::make_simulation(drop_on_meshed_floor());
    auto out = Hdf5Output::create({(root / "other.h5").string(), 4});
    EnergyTally tally;
    auto run = RunController::create(schedule(kEnd, checkpoint)).value();
    run.add_observer(out.value().get());
    run.add_observer(&tally);
    ASSERT_FALSE(run.continue_from(checkpoint.string(), sim).has_value());
    const auto e = run.run(sim);
    ASSERT_TRUE(e.has_value());
    EXPECT_NE(e->find("not opened to continue"), std::string::npos) << *e;
  }
  // A file that is not HDF5 cannot be reopened.
  std::ofstream(root / "broken.h5") << "half a file";
  Hdf5OutputSettings hs{(root / "broken.h5").string(), 4};
  hs.continue_existing = true;
  const auto reopened = Hdf5Output::create(hs);
  ASSERT_FALSE(reopened.ok());
  EXPECT_NE(reopened.error().find("cannot reopen"), std::string::npos) << reopened.error();
  fs::remove_all(root);
}

std::vector<Vec3> positions_by_id(const Simulation& sim) { return test::by_id(sim.particles(), sim.particles().position); }

// Checkpoints wait for a step that rebuilt the neighbour list, where writing one re-sorts and
// rebuilds to the same order and list: a churning drum of 350 spheres with checkpoints every
// 5 ms ends exactly where it ends without them, while rebuilds at other steps (what checkpoints
// at the exact multiples of their cadence did) change its bits.
TEST(RunContinuationThreaded, CheckpointsLeaveTheRunsBitsAsTheyWere) {
  const fs::path checkpoint = fs::temp_directory_path() / "dem_run_checkpoints_unchanged.bin";
  auto settings = [] {
    SimulationSettings s = test::turning_drum_bed(350, 0);
    s.models.rolling = RollingModel::epsd;  // rolling histories are carried too
    s.time_step_s = 1e-5;
    return s;
  };
  Simulation plain = test::make_simulation(settings());
  ASSERT_FALSE(RunController::create({0.03, 0.0, 0.0, 0.0, ""}).value().run(plain).has_value());
  Simulation checked = test::make_simulation(settings());
  ASSERT_FALSE(RunController::create({0.03, 0.0, 0.0, 0.005, checkpoint.string()}).value().run(checked).has_value());
  ASSERT_GT(plain.particle_contacts(), 200u);
  ASSERT_GT(plain.neighbour_rebuilds(), 15u);
  EXPECT_EQ(checked.neighbour_rebuilds(), plain.neighbour_rebuilds() + 5);  // the checkpoints' own
  const auto a = positions_by_id(plain), b = positions_by_id(checked);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
  Simulation poked = test::make_simulation(settings());
  for (int k = 1; k <= 3000; ++k) {
    poked.step();
    if (k % 500 == 0 && !poked.list_built_at_this_step()) poked.rebuild_now();
  }
  const auto c = positions_by_id(poked);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(Vec3)), 0);
  // The last checkpoint fell due at 25 ms and was written at the first rebuild from then on.
  Simulation read = test::make_simulation(settings());
  ASSERT_FALSE(read_checkpoint(checkpoint.string(), read).has_value());
  EXPECT_GE(read.step_count(), 2500u);
  EXPECT_LT(read.step_count(), 3000u);
  fs::remove(checkpoint);
}

// A sphere at rest never rebuilds its list: a checkpoint due is written anyway one cadence
// interval later.
TEST(RunContinuation, ACheckpointDueIsWrittenWithinOneMoreIntervalWithoutARebuild) {
  const fs::path checkpoint = fs::temp_directory_path() / "dem_run_checkpoint_at_rest.bin";
  fs::remove(checkpoint);
  const Material m = test::test_material(0.5, 0.5, 0.0, 1e8);
  const double r = 2e-3;
  const double delta = test::resting_overlap(test::effective_youngs(m), r, test::sphere_mass(m, r) * 9.81);
  SimulationSettings s;
  s.materials = {m};
  s.walls = {test::floor_plane()};
  s.particles = {test::sphere({0, 0, r - delta}, r)};
  s.time_step_s = 1e-5;
  Simulation plain = test::make_simulation(s);
  ASSERT_FALSE(RunController::create({0.0035, 0.0, 0.0, 0.0, ""}).value().run(plain).has_value());
  Simulation sim = test::make_simulation(s);
  ASSERT_FALSE(RunController::create({0.0035, 0.0, 0.0, 0.001, checkpoint.string()}).value().run(sim).has_value());
  Simulation read = test::make_simulation(s);
  ASSERT_FALSE(read_checkpoint(checkpoint.string(), read).has_value());
  EXPECT_EQ(read.step_count(), 200u);  // due at step 100, forced at 200 (the last, due at 300, at 400: past the end)
  EXPECT_EQ(sim.neighbour_rebuilds(), plain.neighbour_rebuilds() + 1);  // the forced one
  fs::remove(checkpoint);
}

// An inflow's particles and its own state are untouched by checkpoints: a bed falling into a
// box while an inflow feeds it ends, with checkpoints, where it ends without them. (Particles
// added after a step's rebuild make a checkpoint wait for the next step's list; in this run
// the bits come out the same without that wait too.)
TEST(RunContinuationThreaded, CheckpointsLeaveAnInflowRunsBitsAsTheyWere) {
  const fs::path checkpoint = fs::temp_directory_path() / "dem_run_checkpoints_inflow.bin";
  test::FillingBox box = test::filling_box(0.1);
  SimulationSettings& s = box.settings;
  // A bed already falling into the box, so that the spheres touch several others and the
  // summation order shows in the bits.
  RandomFillSettings bed;
  bed.region.min_m = {-0.02, -0.02, 0.0};
  bed.region.max_m = {0.02, 0.02, 0.025};
  bed.min_radius_m = 0.9e-3;
  bed.max_radius_m = 1e-3;
  bed.target_count = 800;
  s.particles = random_fill(bed).value();
  s.threads = 2;
  s.min_particles_per_thread = 1;
  auto run_with = [&](double checkpoint_every_s) {
    Simulation sim = test::make_simulation(s);
    auto run = RunController::create({0.03, 0.0, 0.0, checkpoint_every_s, checkpoint.string()}).value();
    run.add_inflow(InflowSource::create(box.inflow).value());
    EXPECT_FALSE(run.run(sim).has_value());
    return sim;
  };
  const Simulation plain = run_with(0.0);
  const Simulation checked = run_with(0.002);
  ASSERT_GT(plain.particles().size(), 50u);
  ASSERT_EQ(plain.particles().size(), checked.particles().size());
  EXPECT_EQ(checked.neighbour_rebuilds(), plain.neighbour_rebuilds() + 14);  // due at 2, 4, ..., 28 ms
  const auto a = positions_by_id(plain), b = positions_by_id(checked);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
  fs::remove(checkpoint);
}

// Particles added after a step's rebuild (as an inflow adds them) are not in that list yet: the
// step no longer counts as one whose list a checkpoint would rebuild unchanged.
TEST(RunContinuationThreaded, ParticlesAddedAfterARebuildMakeTheListStale) {
  Simulation sim = test::make_simulation(test::turning_drum_bed(120, 0));
  int steps = 0;
  do {
    sim.step();
  } while (!sim.list_built_at_this_step() && ++steps < 5000);
  ASSERT_TRUE(sim.list_built_at_this_step()) << "no rebuild in 5000 steps";
  const ParticleSpec far = test::sphere({0.0, 0.0, 0.5}, 1e-3);
  ASSERT_FALSE(sim.add_particles(std::span<const ParticleSpec>(&far, 1)).has_value());
  EXPECT_FALSE(sim.list_built_at_this_step());
  sim.step();  // the added particle's rebuild
  EXPECT_TRUE(sim.list_built_at_this_step());
}

// A short or damaged state never reads past its end: every read after the first failure fails.
TEST(RunContinuation, StateReaderRefusesAShortOrDamagedState) {
  StateWriter w;
  w.put(std::uint64_t(7));
  w.put(std::vector<double>{1.0, 2.0, 3.0});
  w.put(std::string("tag"));
  {
    StateReader r(w.bytes());
    std::uint64_t n = 0;
    std::vector<double> v;
    std::string t;
    EXPECT_TRUE(r.get(n) && r.get(v) && r.get(t));
    EXPECT_EQ(n, 7u);
    EXPECT_EQ(v, (std::vector<double>{1.0, 2.0, 3.0}));
    EXPECT_EQ(t, "tag");
    EXPECT_TRUE(r.at_end());
  }
  const std::string cut = w.bytes().substr(0, w.bytes().size() - 2);
  {
    StateReader r(cut);
    std::uint64_t n = 0;
    std::vector<double> v;
    std::string t;
    EXPECT_TRUE(r.get(n) && r.get(v));
    EXPECT_FALSE(r.get(t));
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.get(n));  // stays failed
  }
  std::string huge = w.bytes();
  const std::uint64_t absurd = std::uint64_t(1) << 60;  // the vector's length, damaged
  std::memcpy(huge.data() + sizeof(std::uint64_t), &absurd, sizeof absurd);
  StateReader r(huge);
  std::uint64_t n = 0;
  std::vector<double> v;
  EXPECT_TRUE(r.get(n));
  EXPECT_FALSE(r.get(v));
  EXPECT_TRUE(v.empty());
}

}  // namespace
}  // namespace plowshare::dem
