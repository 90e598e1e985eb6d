#include "dem/Checkpoint.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "DemTestSupport.h"
#include "dem/ClumpInsertion.h"
#include "dem/InflowSource.h"
#include "dem/RandomFill.h"

namespace plowshare::dem {
namespace {

// On two threads for the restart tests (the thread ranges are part of what a restart restores),
// on one for the others.
SimulationSettings churning_box(int threads = 2) {
  SimulationSettings s = test::turning_drum_bed(120, 0);
  s.threads = threads;
  s.models.rolling = RollingModel::epsd;  // exercise the rolling history too
  s.energy_ledger = true;                 // and the ledger's sums
  s.time_step_s = 1e-5;
  return s;
}

using test::by_id;

TEST(CheckpointThreaded, RestartContinuesBitwiseIdentically) {
  const auto path = std::filesystem::temp_directory_path() / "dem_checkpoint_test.bin";
  Simulation original = test::make_simulation(churning_box());
  original.run_steps(3000);
  ASSERT_FALSE(write_checkpoint(original, path.string()).has_value());
  original.run_steps(3000);

  Simulation restarted = test::make_simulation(churning_box());
  ASSERT_FALSE(read_checkpoint(path.string(), restarted).has_value());
  EXPECT_EQ(restarted.step_count(), 3000u);
  restarted.run_steps(3000);

  ASSERT_GT(original.particle_contacts(), 10u);
  const auto a = by_id(original.particles(), original.particles().position);
  const auto b = by_id(restarted.particles(), restarted.particles().position);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
  const auto wa = by_id(original.particles(), original.particles().omega);
  const auto wb = by_id(restarted.particles(), restarted.particles().omega);
  EXPECT_EQ(std::memcmp(wa.data(), wb.data(), wa.size() * sizeof(Vec3)), 0);
  const EnergyLedger& la = original.energy_ledger();
  const EnergyLedger& lb = restarted.energy_ledger();
  EXPECT_GT(la.wall_work_j, 0.0);
  EXPECT_EQ(std::memcmp(&la, &lb, sizeof la), 0);
  std::filesystem::remove(path);
}

TEST(CheckpointThreaded, RestartWithClumpsContinuesBitwiseIdentically) {
  const auto path = std::filesystem::temp_directory_path() / "dem_checkpoint_clumps_test.bin";
  auto settings = [] {
    SimulationSettings s = test::turning_drum_bed(60, 25);
    s.models.rolling = RollingModel::epsd;
    s.time_step_s = 1e-5;
    return s;
  };
  Simulation original = test::make_simulation(settings());
  original.run_steps(3000);
  ASSERT_FALSE(write_checkpoint(original, path.string()).has_value());
  original.run_steps(3000);
  Simulation restarted = test::make_simulation(settings());
  ASSERT_FALSE(read_checkpoint(path.string(), restarted).has_value());
  restarted.run_steps(3000);
  ASSERT_GT(original.particle_contacts(), 10u);
  const BodyStore& a = original.bodies();
  const BodyStore& b = restarted.bodies();
  ASSERT_EQ(a.size(), 25u);
  EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), a.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(a.orientation.data(), b.orientation.data(), a.size() * sizeof(Quaternion)), 0);
  EXPECT_EQ(std::memcmp(a.body_momentum.data(), b.body_momentum.data(), a.size() * sizeof(Vec3)), 0);
  const auto pa = by_id(original.particles(), original.particles().position);
  const auto pb = by_id(restarted.particles(), restarted.particles().position);
  EXPECT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(Vec3)), 0);
  std::filesystem::remove(path);
}

TEST(Checkpoint, InflowContinuesIdenticallyAfterRestart) {
  const auto path = std::filesystem::temp_directory_path() / "dem_checkpoint_inflow.bin";
  const test::FillingBox box = test::filling_box(0.01);
  const SimulationSettings& s = box.settings;
  const InflowSource source = InflowSource::create(box.inflow).value();
  auto advance = [&](Simulation& sim, int steps) {
    for (int k = 0; k < steps; ++k) {
      sim.step();
      source.apply(sim);
    }
  };
  Simulation original = test::make_simulation(s);
  advance(original, 3000);
  ASSERT_FALSE(write_checkpoint(original, path.string()).has_value());
  advance(original, 3000);
  Simulation restarted = test::make_simulation(s);
  ASSERT_FALSE(read_checkpoint(path.string(), restarted).has_value());
  advance(restarted, 3000);
  ASSERT_EQ(original.particles().size(), restarted.particles().size());
  ASSERT_GT(original.particles().size(), 50u);
  const auto a = by_id(original.particles(), original.particles().position);
  const auto b = by_id(restarted.particles(), restarted.particles().position);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
  std::filesystem::remove(path);
}

TEST(Checkpoint, TwoEqualStatesWriteTheSameBytesWhateverTheirPadding) {
  // A slot's padding holds what the stack held when the slot was last reset; the files must
  // not depend on it. Scribble over one state's padding and compare the files byte for byte.
#if !defined(__has_builtin)
  GTEST_SKIP() << "the compiler cannot clear padding (no __builtin_clear_padding)";
#elif !__has_builtin(__builtin_clear_padding)
  GTEST_SKIP() << "the compiler cannot clear padding (no __builtin_clear_padding)";
#endif
  const auto dir = std::filesystem::temp_directory_path();
  const auto clean = dir / "dem_checkpoint_padding_a.bin", scribbled = dir / "dem_checkpoint_padding_b.bin";
  Simulation a = test::make_simulation(churning_box(1));
  Simulation b = test::make_simulation(churning_box(1));
  a.run_steps(200);
  b.run_steps(200);
  ParticleStore& p = const_cast<ParticleStore&>(b.particles());
  constexpr std::size_t wall_pad = offsetof(WallContactSlot, state) - sizeof(WallContactSlot::face);
  constexpr std::size_t mesh_pad = offsetof(MeshContactSlot, point_rest_m) - sizeof(MeshContactSlot::mesh);
  static_assert(wall_pad > 0 && mesh_pad > 0);  // else this test has nothing to scribble on
  for (auto& slot : p.wall_slots)
    std::memset(reinterpret_cast<char*>(&slot) + sizeof slot.face, 0xAB, wall_pad);
  for (auto& slot : p.mesh_slots)
    std::memset(reinterpret_cast<char*>(&slot) + sizeof slot.mesh, 0xCD, mesh_pad);
  ASSERT_FALSE(write_checkpoint(a, clean.string()).has_value());
  ASSERT_FALSE(write_checkpoint(b, scribbled.string()).has_value());
  auto bytes = [](const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(in), {});
  };
  const auto x = bytes(clean), y = bytes(scribbled);
  EXPECT_GT(x.size(), 1000u);
  EXPECT_TRUE(x == y);
  std::filesystem::remove(clean);
  std::filesystem::remove(scribbled);
}

TEST(Checkpoint, RefusesAForeignOrTruncatedFile) {
  const auto path = std::filesystem::temp_directory_path() / "dem_checkpoint_bad.bin";
  Simulation sim = test::make_simulation(churning_box(1));
  sim.run_steps(10);
  ASSERT_FALSE(write_checkpoint(sim, path.string()).has_value());
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  Simulation other = test::make_simulation(churning_box(1));
  const auto e = read_checkpoint(path.string(), other);
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("truncated"), std::string::npos);
  SimulationSettings different = churning_box(1);
  different.time_step_s = 1e-6;
  ASSERT_FALSE(write_checkpoint(sim, path.string()).has_value());
  Simulation third = test::make_simulation(different);
  EXPECT_TRUE(read_checkpoint(path.string(), third).has_value());
  std::filesystem::remove(path);
}

TEST(Checkpoint, RefusesTwoParticlesWithOneId) {
  const auto path = std::filesystem::temp_directory_path() / "dem_checkpoint_twice.bin";
  Simulation sim = test::make_simulation(churning_box(1));
  sim.run_steps(10);
  ASSERT_GE(sim.particles().size(), 2u);
  sim.mutable_particles().id[1] = sim.particles().id[0];
  ASSERT_FALSE(write_checkpoint(sim, path.string()).has_value());
  Simulation other = test::make_simulation(churning_box(1));
  const auto e = read_checkpoint(path.string(), other);
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("given twice"), std::string::npos) << *e;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace plowshare::dem
