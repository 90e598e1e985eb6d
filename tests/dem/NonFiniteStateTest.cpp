// A run whose state turns non-finite stops, naming the step and the particle, instead of
// running on in NaN or hanging in the neighbour list; a particle behind a closed box face is
// refused at set-up.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "DemTestSupport.h"
#include "dem/RunController.h"

namespace plowshare::dem {
namespace {

using test::sphere;
using test::test_material;

SimulationSettings two_spheres() {
  SimulationSettings s;
  s.materials = {test_material()};
  s.particles = {sphere({0, 0, 0.1}, 0.01), sphere({0.05, 0, 0.1}, 0.01)};
  s.walls = {test::floor_plane()};
  s.time_step_s = 1e-5;
  s.threads = 1;
  return s;
}

}  // namespace

TEST(NonFiniteState, TheNeighbourListOfABlownUpStateIsBuiltAndTheRunStopsNamingTheParticle) {
  auto created = Simulation::create(two_spheres());
  ASSERT_TRUE(created) << created.error();
  Simulation sim = std::move(created).value();
  sim.run_steps(10);
  EXPECT_FALSE(sim.non_finite_state());
  // Particle id 1 flies off to infinity: the grid's extent would be infinite.
  ParticleStore& p = sim.mutable_particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] == 1) p.position[i].x = std::numeric_limits<double>::infinity();
  sim.rebuild_now();  // returns: the list leaves the particle out of the grid's extent
  const auto fault = sim.non_finite_state();
  ASSERT_TRUE(fault);
  EXPECT_NE(fault->find("particle 1 has a non-finite position"), std::string::npos) << *fault;
  EXPECT_NE(fault->find("step 10"), std::string::npos) << *fault;

  RunSchedule schedule;
  schedule.end_time_s = 1.0;  // 100 000 steps: the run must stop long before
  auto run = RunController::create(schedule);
  ASSERT_TRUE(run);
  const auto stopped = run.value().run(sim);
  ASSERT_TRUE(stopped);
  EXPECT_NE(stopped->find("non-finite"), std::string::npos) << *stopped;
  EXPECT_LE(sim.step_count(), 10u + 64u);
}

TEST(NonFiniteState, APositionOffTheNeighbourGridIsAsFatalAsANonFiniteOne) {
  auto created = Simulation::create(two_spheres());
  ASSERT_TRUE(created);
  Simulation sim = std::move(created).value();
  sim.mutable_particles().position[1].y = 1e301;  // finite, but beyond what the grid takes
  sim.rebuild_now();
  const auto fault = sim.non_finite_state();
  ASSERT_TRUE(fault);
  EXPECT_NE(fault->find("a position beyond 1e300 m"), std::string::npos) << *fault;
}

TEST(NonFiniteState, ANaNVelocityIsFoundWithinOneCheckInterval) {
  auto created = Simulation::create(two_spheres());
  ASSERT_TRUE(created);
  Simulation sim = std::move(created).value();
  ParticleStore& p = sim.mutable_particles();
  p.velocity[0].z = std::numeric_limits<double>::quiet_NaN();
  RunSchedule schedule;
  schedule.end_time_s = 0.01;
  auto run = RunController::create(schedule);
  ASSERT_TRUE(run);
  const auto stopped = run.value().run(sim);
  ASSERT_TRUE(stopped);
  EXPECT_NE(stopped->find("has a non-finite"), std::string::npos) << *stopped;
  EXPECT_LE(sim.step_count(), 64u);
}

TEST(NonFiniteState, AParticleBehindAClosedBoxFaceIsRefused) {
  SimulationSettings s = two_spheres();
  WallSettings box;
  box.name = "bin";
  box.shape = WallShape::box;
  box.min_m = {-0.1, -0.1, 0.2};
  box.max_m = {0.1, 0.1, 0.4};
  s.walls = {box};
  auto refused = Simulation::create(s);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("particle 0"), std::string::npos) << refused.error();
  EXPECT_NE(refused.error().find("closed face z- of box wall 'bin'"), std::string::npos) << refused.error();
  // With the bottom face open they lie beyond no closed face: accepted.
  s.walls[0].open_faces[4] = true;
  EXPECT_TRUE(Simulation::create(s));
}

}  // namespace plowshare::dem
