// Placing clumps: orientations are uniform rotations and reproducible, lattice and random
// fills never overlap, and an inflow of clumps keeps its mass rate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "DemTestSupport.h"
#include "dem/ClumpInsertion.h"
#include "dem/InflowSource.h"

namespace plowshare::dem {
namespace {

TEST(ClumpInsertion, RandomOrientationsAreUniformRotations) {
  UniformRandom rng(5);
  const int n = 40000;
  // For uniform rotations a fixed body axis points everywhere alike: the mean of the rotated
  // axis vanishes and the mean square of each component is 1/3; the rotation angle follows the
  // Haar density (1 - cos theta) / pi.
  Vec3 mean{};
  double z2 = 0.0, x2 = 0.0, w_abs = 0.0;
  for (int k = 0; k < n; ++k) {
    const Quaternion q = random_orientation(rng);
    const double len = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    ASSERT_NEAR(len, 1.0, 1e-14);
    const Vec3 a = q.rotate({0.0, 0.0, 1.0});
    mean += a * (1.0 / n);
    z2 += a.z * a.z / n;
    x2 += q.rotate({1.0, 0.0, 0.0}).x * q.rotate({1.0, 0.0, 0.0}).x / n;
    w_abs += std::abs(q.w) / n;
  }
  const double sigma = 1.0 / std::sqrt(3.0 * n);
  EXPECT_LT(norm(mean), 5 * sigma);
  EXPECT_NEAR(z2, 1.0 / 3.0, 0.01);
  EXPECT_NEAR(x2, 1.0 / 3.0, 0.01);
  // Rotation angle of the Haar measure: E|w| = E|cos(theta/2)| = 4 / (3 pi) (about 5 sigma).
  EXPECT_NEAR(w_abs, 4.0 / (3.0 * std::numbers::pi), 0.006);
  UniformRandom a(9), b(9);
  const Quaternion qa = random_orientation(a), qb = random_orientation(b);
  EXPECT_EQ(qa.w, qb.w);
  EXPECT_EQ(qa.z, qb.z);
}

TEST(ClumpInsertion, LatticeAndRandomFillsOfGrainsDoNotOverlap) {
  const ClumpTemplate t = corn_starch_clump(4e-3).value();
  Region box;
  box.min_m = {0, 0, 0};
  box.max_m = {0.03, 0.03, 0.03};
  ClumpSpec proto;
  auto lattice = clump_lattice(box, t, proto, 0.0, 3);
  ASSERT_GT(lattice.size(), 50u);
  RandomFillSettings f;
  f.region.min_m = {0, 0, 0.035};
  f.region.max_m = {0.03, 0.03, 0.06};
  f.target_count = 100;
  f.seed = 4;
  const auto existing = bounding_spheres(lattice, std::span<const ClumpTemplate>(&t, 1));
  auto random = random_clump_fill(f, t, proto, existing);
  ASSERT_TRUE(random) << random.error();
  ASSERT_EQ(random->size(), 100u);
  SimulationSettings s;
  s.materials = {test::test_material()};
  s.clump_templates = {t};
  s.clumps = lattice;
  s.clumps.insert(s.clumps.end(), random->begin(), random->end());
  Simulation sim = test::make_simulation(s);
  sim.step();
  EXPECT_EQ(sim.particle_contacts(), 0u);  // no member touches a member of another clump
  EXPECT_EQ(sim.particles().size(), 11 * s.clumps.size());
  // Orientations differ from clump to clump and repeat for the same seed.
  EXPECT_NE(lattice[0].orientation.w, lattice[1].orientation.w);
  EXPECT_EQ(clump_lattice(box, t, proto, 0.0, 3)[7].orientation.x, lattice[7].orientation.x);
}

TEST(ClumpInsertion, InflowOfClumpsKeepsItsMassRate) {
  SimulationSettings s;
  s.materials = {test::test_material()};
  s.walls = {test::box_wall({-0.05, -0.05, 0}, {0.05, 0.05, 0.2}, true)};
  s.clump_templates = {corn_starch_clump(3e-3).value()};
  s.time_step_s = 1e-5;
  Simulation sim = test::make_simulation(s);
  InflowSettings in;
  in.region.min_m = {-0.04, -0.04, 0.15};
  in.region.max_m = {0.04, 0.04, 0.16};
  in.mass_rate_kg_s = 0.02;
  in.clump_template = 0;
  in.velocity_m_s = {0, 0, -0.5};
  in.family = 3;
  const InflowSource source = InflowSource::create(in).value();
  for (int k = 0; k < 5000; ++k) {
    sim.step();
    source.apply(sim);
  }
  double mass = 0;
  for (std::size_t k = 0; k < sim.bodies().size(); ++k) {
    EXPECT_EQ(sim.bodies().family[k], 3u);
    mass += sim.bodies().mass[k];
  }
  const double m1 = s.clump_templates[0].mass_kg(s.materials[0].density_kg_m3);
  ASSERT_GT(sim.bodies().size(), 20u);
  EXPECT_NEAR(mass, 0.02 * 0.05, 2 * m1);
  EXPECT_EQ(sim.particles().size(), 11 * sim.bodies().size());
}

}  // namespace
}  // namespace plowshare::dem
