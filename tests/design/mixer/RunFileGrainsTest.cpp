// A run file's snapshots read back as the Lacey index's grains (free spheres with their own
// volume, clumps once each at their centre of mass with their template's solid volume, the
// components by material; the index of the grains read equals that of the grains written),
// and the index over a run written into its file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "../../support/SmallCases.h"
#include "dem/ClumpTemplate.h"
#include "dem/Hdf5Output.h"
#include "dem/RunController.h"
#include "dem/Simulation.h"
#include "dem/Hdf5Tables.h"
#include "design/mixer/LaceySeries.h"
#include "design/mixer/RunFileGrains.h"

using namespace plowshare;
using namespace plowshare::design::mixer;

namespace {

dem::Material material(const char* name, double density) {
  dem::Material m;
  m.name = name;
  m.youngs_modulus_pa = 1e7;
  m.density_kg_m3 = density;
  return m;
}

dem::ParticleSpec sphere(dem::Vec3 x, double r, unsigned mat) {
  dem::ParticleSpec p;
  p.position_m = x;
  p.radius_m = r;
  p.material = mat;
  return p;
}

// Three soda spheres and two corn-starch clumps in a line, run for 2 ms without gravity, one
// state written every `every_s`.
dem::SimulationSettings mixed_settings() {
  dem::SimulationSettings s;
  s.materials = {material("soda", 2200.0), material("starch", 1450.0)};
  s.clump_templates = {dem::corn_starch_clump(3e-3).value()};
  dem::ClumpSpec c;
  c.material = 1;
  for (double x : {0.0, 0.02}) {
    c.position_m = {x, 0.05, 0.05};
    s.clumps.push_back(c);
  }
  for (double x : {-0.02, -0.04, -0.06}) s.particles.push_back(sphere({x, 0.05, 0.05}, 2e-3, 0));
  s.gravity_m_s2 = {0, 0, 0};
  s.time_step_s = 1e-5;
  return s;
}

void write_mixed_run(const std::string& path, double every_s) {
  dem::Simulation sim = std::move(dem::Simulation::create(mixed_settings())).value();
  auto out = dem::Hdf5Output::create({path, 4});
  ASSERT_TRUE(out) << out.error();
  auto run = dem::RunController::create({0.002, every_s, every_s, 0.0, ""}).value();
  run.add_observer(out.value().get());
  ASSERT_FALSE(run.run(sim));
  ASSERT_FALSE(out.value()->close());
}

}  // namespace

TEST(RunFileGrains, SpheresAndClumpsComeBackAsGrainsOfTheirComponent) {
  const auto dir = test::fresh_folder("plowshare-run-file-grains");
  const std::string path = (dir / "mix.h5").string();
  const dem::SimulationSettings s = mixed_settings();
  write_mixed_run(path, 0.001);

  auto read = read_grain_snapshots(path, {1});
  ASSERT_TRUE(read) << read.error();
  // One state every 1 ms to the end; /final, at the last snapshot's time, adds none.
  ASSERT_EQ(read->size(), 2u);
  EXPECT_NEAR(read->front().time_s, 0.001, 1e-12);
  EXPECT_NEAR(read->back().time_s, 0.002, 1e-12);
  const auto& grains = read->front().grains;
  ASSERT_EQ(grains.size(), 5u);  // 3 spheres + 2 clumps, not their 22 members
  int starch = 0;
  for (const auto& g : grains) {
    if (g.reference) {
      ++starch;
      EXPECT_NEAR(g.volume_m3, s.clump_templates[0].volume_m3, 1e-18);
      EXPECT_NEAR(g.centre_m.z, 0.05, 1e-9);
    } else {
      EXPECT_NEAR(g.volume_m3, 4.0 / 3.0 * std::numbers::pi * 8e-9, 1e-18);
    }
  }
  EXPECT_EQ(starch, 2);
  // The index of what was read is that of the same grains built by hand.
  const auto chamber = mixing_chamber({0, 0, 0.05}, {0, 1, 0}, 0.1, 0.1);
  std::vector<MixingGrain> by_hand;
  for (const auto& p : s.particles) by_hand.push_back({p.position_m, 4.0 / 3.0 * std::numbers::pi * 8e-9, false});
  for (const auto& k : s.clumps) by_hand.push_back({k.position_m, s.clump_templates[0].volume_m3, true});
  const LaceyResult a = lacey_index(grains, chamber, 0.05), b = lacey_index(by_hand, chamber, 0.05);
  ASSERT_TRUE(a.index && b.index);
  EXPECT_NEAR(*a.index, *b.index, 1e-9);
  EXPECT_NEAR(a.phi_m, b.phi_m, 1e-12);

  // A cadence that misses the end: the final state comes last.
  const std::string odd = (dir / "odd.h5").string();
  write_mixed_run(odd, 0.0015);
  auto odd_read = read_grain_snapshots(odd, {1});
  ASSERT_TRUE(odd_read) << odd_read.error();
  EXPECT_NEAR(odd_read->back().time_s, 0.002, 1e-12);
  EXPECT_EQ(odd_read->back().grains.size(), 5u);

  EXPECT_FALSE(read_grain_snapshots((dir / "missing.h5").string(), {1}));
}

TEST(LaceySeries, EachSnapshotsIndexGoesIntoTheRunFileAtEveryVoxelSize) {
  const auto dir = test::fresh_folder("plowshare-lacey-series");
  const std::string path = (dir / "mix.h5").string();
  write_mixed_run(path, 0.0005);
  const auto chamber = mixing_chamber({0, 0, 0.05}, {0, 1, 0}, 0.1, 0.1);
  auto series = append_lacey_series(path, chamber, {1}, {0.05, 0.025});
  ASSERT_TRUE(series) << series.error();
  ASSERT_EQ(series->size(), 2u);
  auto grains = read_grain_snapshots(path, {1});
  ASSERT_TRUE(grains);
  for (const auto& run : series.value()) {
    const std::string g = run.voxel_size_m == 0.05 ? "/metrics/lacey/50mm" : "/metrics/lacey/25mm";
    const auto index = dem::read_hdf5_dataset(path, g + "/index");
    const auto time = dem::read_hdf5_dataset(path, g + "/time_s");
    ASSERT_TRUE(index && time) << g;
    ASSERT_EQ(index->real.size(), grains->size()) << g;
    for (std::size_t k = 0; k < grains->size(); ++k) {
      const LaceyResult direct = lacey_index(grains.value()[k].grains, chamber, run.voxel_size_m);
      EXPECT_DOUBLE_EQ(index->real[k], *direct.index) << g << " row " << k;
      EXPECT_DOUBLE_EQ(time->real[k], grains.value()[k].time_s);
    }
  }
  // The same group again is refused, naming the file: a run's metrics are written once.
  auto again = append_lacey_series(path, chamber, {1}, {0.05});
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().find("mix.h5"), std::string::npos) << again.error();
}

TEST(LaceySeries, TheTimeToALevelIsWhenTheIndexStaysAtOrAboveIt) {
  LaceySeries s;
  const double times[] = {0.0, 1.0, 2.0, 3.0, 4.0}, values[] = {0.5, 0.96, 0.94, 0.97, 0.98};
  for (int k = 0; k < 5; ++k) {
    LaceySample sample;
    sample.time_s = times[k];
    sample.result.index = values[k];
    s.samples.push_back(sample);
  }
  EXPECT_EQ(time_to_reach(s, 0.95), std::optional<double>(3.0));  // not 1.0: it fell back below
  EXPECT_EQ(time_to_reach(s, 0.97), std::optional<double>(3.0));
  EXPECT_FALSE(time_to_reach(s, 0.99));
}
