// Seeded pair histories (a peer's settled bed) act as if they had been carried: the first
// force is the tangential spring's -k_t xi, with k_t = 8 G* sqrt(R* delta).
#include <gtest/gtest.h>

#include <cmath>

#include "DemTestSupport.h"

namespace plowshare::dem {
namespace {

using test::sphere;

constexpr double kR = 1e-3;
constexpr double kOverlap = 2e-5;

SimulationSettings pressed_pair() {
  SimulationSettings s;
  s.materials = {test::test_material(0.5, 0.5, 0.0, 1e7)};
  s.gravity_m_s2 = {};
  s.particles = {sphere({0, 0, 0}, kR), sphere({2 * kR - kOverlap, 0, 0}, kR)};
  s.time_step_s = 1e-7;
  return s;
}

TEST(SeededContacts, FirstForceIsTheSeededSpring) {
  const Material m = test::test_material(0.5, 0.5, 0.0, 1e7);
  const double g_star = m.youngs_modulus_pa / (2.0 * (1.0 + m.poisson_ratio)) / (2.0 * (2.0 - m.poisson_ratio));
  const double kt = 8.0 * g_star * std::sqrt(0.5 * kR * kOverlap);
  const double xi = 1e-7;  // well below the Coulomb limit
  Simulation seeded = test::make_simulation(pressed_pair());
  KeyedContact c;
  c.low_id = 0;
  c.high_id = 1;
  c.state.tangential_m = {0, 0, xi};
  c.state.age_s = 1.0;
  ASSERT_FALSE(seeded.seed_contacts({c}).has_value());
  seeded.step();
  const auto& p = seeded.particles();
  const std::uint32_t i0 = seeded.particle_index(0), i1 = seeded.particle_index(1);
  ASSERT_LT(kt * xi, 0.5 * 0.5 * (4.0 / 3.0) * test::effective_youngs(m) * std::sqrt(0.5 * kR) *
                         std::pow(kOverlap, 1.5));
  EXPECT_NEAR(p.force[i0].z / (-kt * xi), 1.0, 1e-3);
  EXPECT_NEAR(p.force[i1].z / (kt * xi), 1.0, 1e-3);
  // Without the seed the pair starts unsheared.
  Simulation fresh = test::make_simulation(pressed_pair());
  fresh.step();
  EXPECT_LT(std::abs(fresh.particles().force[0].z), 1e-6 * kt * xi);
}

TEST(SeededContacts, RefusesBadIdsDuplicatesAndLateSeeds) {
  Simulation sim = test::make_simulation(pressed_pair());
  KeyedContact c;
  c.low_id = 0;
  c.high_id = 2;
  EXPECT_NE(sim.seed_contacts({c}).value_or("").find("ids must be"), std::string::npos);
  c.high_id = 1;
  EXPECT_NE(sim.seed_contacts({c, c}).value_or("").find("given twice"), std::string::npos);
  sim.step();
  EXPECT_NE(sim.seed_contacts({c}).value_or("").find("before the first step"), std::string::npos);
}

}  // namespace
}  // namespace plowshare::dem
