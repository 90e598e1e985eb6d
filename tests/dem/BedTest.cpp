#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "DemTestSupport.h"
#include "dem/ClumpInsertion.h"
#include "dem/RandomFill.h"

namespace plowshare::dem {
namespace {

using test::test_material;

std::vector<ParticleSpec> fill_box(Vec3 lo, Vec3 hi, double r, std::size_t count,
                                   std::uint64_t seed, double speed = 0.0) {
  RandomFillSettings f;
  f.region.min_m = lo;
  f.region.max_m = hi;
  f.min_radius_m = 0.8 * r;
  f.max_radius_m = r;
  f.target_count = count;
  f.seed = seed;
  auto out = random_fill(f);
  EXPECT_TRUE(out.ok()) << out.error();
  UniformRandom rng(seed + 7);
  for (auto& p : out.value())
    p.velocity_m_s = {speed * (rng.next() - 0.5), speed * (rng.next() - 0.5),
                      speed * (rng.next() - 0.5)};
  return out.value();
}

SimulationSettings shaken_box(int threads) {
  SimulationSettings s;
  s.materials = {test_material(0.5, 0.5, 0.2, 1e7)};
  const double r = 1e-3;
  s.walls = {test::box_wall({0, 0, 0}, {0.012, 0.012, 0.03}, false)};
  s.particles = fill_box({0, 0, 0}, {0.012, 0.012, 0.03}, r, 300, 11, 0.5);
  s.time_step_s = 5e-6;
  s.threads = threads;
  s.min_particles_per_thread = 1;  // really split 300 particles over the threads
  return s;
}

bool bitwise_equal(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(DeterminismThreaded, SameThreadCountGivesBitwiseIdenticalRuns) {
  for (int threads : {1, 2}) {
    Simulation a = test::make_simulation(shaken_box(threads));
    Simulation b = test::make_simulation(shaken_box(threads));
    a.run_steps(3000);
    b.run_steps(3000);
    ASSERT_GT(a.neighbour_rebuilds(), 2u);
    EXPECT_TRUE(bitwise_equal(a.particles().position, b.particles().position)) << threads;
    EXPECT_TRUE(bitwise_equal(a.particles().omega, b.particles().omega)) << threads;
  }
}

// The shaken box with 40 corn-starch clumps among the spheres.
SimulationSettings shaken_box_with_clumps(int threads) {
  SimulationSettings s = shaken_box(threads);
  s.particles.resize(150);
  s.clump_templates = {corn_starch_clump(2.4e-3).value()};
  RandomFillSettings f;
  f.region.min_m = {0, 0, 0.02};
  f.region.max_m = {0.012, 0.012, 0.03};
  f.target_count = 40;
  f.seed = 3;
  f.velocity_m_s = {0.1, -0.2, -0.3};
  ClumpSpec proto;
  std::vector<ParticleSpec> lower;
  for (const auto& p : s.particles)
    if (p.position_m.z < 0.02 - p.radius_m) lower.push_back(p);
  s.particles = lower;
  s.clumps = random_clump_fill(f, s.clump_templates[0], proto).value();
  return s;
}

TEST(DeterminismThreaded, ClumpsGiveBitwiseIdenticalRunsForAThreadCount) {
  for (int threads : {1, 2}) {
    Simulation a = test::make_simulation(shaken_box_with_clumps(threads));
    Simulation b = test::make_simulation(shaken_box_with_clumps(threads));
    a.run_steps(3000);
    b.run_steps(3000);
    ASSERT_GT(a.neighbour_rebuilds(), 2u);
    ASSERT_EQ(a.active_threads(), threads);
    EXPECT_TRUE(bitwise_equal(a.bodies().position, b.bodies().position)) << threads;
    EXPECT_TRUE(bitwise_equal(a.bodies().body_momentum, b.bodies().body_momentum)) << threads;
    EXPECT_TRUE(bitwise_equal(a.particles().position, b.particles().position)) << threads;
  }
  Simulation one = test::make_simulation(shaken_box_with_clumps(1));
  Simulation two = test::make_simulation(shaken_box_with_clumps(2));
  one.run_steps(200);
  two.run_steps(200);
  double worst = 0.0;
  for (std::size_t k = 0; k < one.bodies().size(); ++k)
    worst = std::max(worst, norm(one.bodies().position[k] - two.bodies().position[k]));
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(one.particle_contacts(), 0u);
}

TEST(DeterminismThreaded, ThreadCountChangesOnlyRoundOff) {
  Simulation a = test::make_simulation(shaken_box(1));
  Simulation b = test::make_simulation(shaken_box(2));
  a.run_steps(200);
  b.run_steps(200);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    worst = std::max(worst, norm(a.particles().position[i] - b.particles().position[i]));
  EXPECT_LT(worst, 1e-9);
}

// The worst relative change of total energy of a frictionless elastic bed over 1e5 steps.
// Without a tangential model the pairs take the scalar law; with Mindlin at zero friction (no
// tangential force) the batch law, in the precision given.
double worst_energy_change_of_elastic_bed(TangentialModel tangential, LawPrecision precision) {
  SimulationSettings s;
  s.materials = {test_material(1.0, 0.0, 0.0, 1e7)};
  s.models.damping = DampingModel::none;
  s.models.tangential = tangential;
  s.models.rolling = RollingModel::none;
  s.models.precision = precision;
  const Vec3 hi{0.01, 0.01, 0.01};
  s.walls = {test::box_wall({0, 0, 0}, hi, false)};
  s.particles = fill_box({0, 0, 0}, hi, 1e-3, 60, 5, 0.4);
  s.max_impact_speed_m_s = 1.0;
  s.time_step_s = 0.0;  // the recommended step
  Simulation sim = test::make_simulation(s);
  const double e0 = sim.energies().total_j();
  double worst = 0.0;
  std::size_t contacts = 0;
  for (int block = 0; block < 100; ++block) {
    sim.run_steps(1000);
    contacts += sim.particle_contacts() + sim.wall_contacts();
    worst = std::max(worst, std::fabs(sim.energies().total_j() - e0));
  }
  EXPECT_EQ(sim.step_count(), 100000u);
  EXPECT_GT(contacts, 10u);  // the bed is really colliding
  return worst / e0;
}

TEST(EnergyConservationSlow, FrictionlessElasticBedKeepsTotalEnergy) {
  const struct {
    TangentialModel tangential;
    LawPrecision precision;
    const char* name;
  } cases[] = {{TangentialModel::none, LawPrecision::double_precision, "no tangential, double"},
               {TangentialModel::mindlin, LawPrecision::double_precision, "Mindlin, double"},
               {TangentialModel::mindlin, LawPrecision::mixed, "Mindlin, mixed"},
               {TangentialModel::mindlin, LawPrecision::single, "Mindlin, float"}};
  for (const auto& c : cases) {
    const double change = worst_energy_change_of_elastic_bed(c.tangential, c.precision);
    std::printf("  %s: largest change of the total energy %.2g\n", c.name, change);
    EXPECT_LT(change, 1e-3) << c.name;
  }
}

// Pair forces computed by several threads: contributions a thread makes to spheres beyond its
// range travel through its spill buffer to the threads that own them. Squeezed spheres in free
// space (no gravity, no walls): on 1 to 4 threads the forces agree with one thread's to rounding
// and sum to zero (Newton's third law), so no spill is lost or added twice, whichever threads'
// ranges a spill reaches.
TEST(PairForcesThreaded, MatchOneThreadAndSumToZeroOnAnyThreadCount) {
  auto squeezed = [](int threads) {
    SimulationSettings s;
    s.materials = {test_material(0.5, 0.5, 0.2, 1e7)};
    s.gravity_m_s2 = {};
    const double r = 1e-3;
    for (int x = 0; x < 7; ++x)
      for (int y = 0; y < 7; ++y)
        for (int z = 0; z < 7; ++z)
          s.particles.push_back(test::sphere({1.96 * r * x, 1.96 * r * y, 1.96 * r * z}, r,
                                             {0.01 * (x - 3), 0.02 * (y - 3), -0.01 * z}));
    s.time_step_s = 2e-7;
    s.threads = threads;
    s.min_particles_per_thread = 1;
    Simulation sim = test::make_simulation(s);
    sim.run_steps(5);
    return test::by_id(sim.particles(), sim.particles().force);
  };
  const std::vector<Vec3> one = squeezed(1);
  double largest = 0.0;
  for (const Vec3& f : one) largest = std::max(largest, std::sqrt(norm2(f)));
  ASSERT_GT(largest, 0.01);  // the spheres do press on each other (Hertz: about 0.04 N a pair)
  for (int threads : {2, 3, 4}) {
    const std::vector<Vec3> split = squeezed(threads);
    ASSERT_EQ(split.size(), one.size());
    double worst = 0.0;
    Vec3 total{};
    for (std::size_t k = 0; k < one.size(); ++k) {
      worst = std::max(worst, std::sqrt(norm2(split[k] - one[k])));
      total += split[k];
    }
    EXPECT_LT(worst, 1e-9 * largest) << threads << " threads";
    EXPECT_LT(std::sqrt(norm2(total)), 1e-9 * largest) << threads << " threads";
  }
}

}  // namespace
}  // namespace plowshare::dem
