// Mesh walls carrying a RigidMotion: a translating plate squeezes spheres to the Hertz force of
// its travel, a servo lid holds its target force on a bed, a lid presses and then turns (the
// spheres between it and the floor roll and orbit at half its rate), and a restart continues
// the motion (pose and servo speed) bitwise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>

#include "DemTestSupport.h"
#include "dem/Checkpoint.h"

namespace plowshare::dem {
namespace {

using test::sphere;
using test::test_material;

constexpr double kR = 2e-3;

// The square [-L/2, L/2]^2 at height z, 2 n^2 triangles.
MeshWallSettings plate(double L, int n, double z) {
  MeshWallSettings m;
  m.name = "lid";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices_m.push_back({-0.5 * L + L * i / n, -0.5 * L + L * j / n, z});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  return m;
}

MotionPhase press(double speed, double start, double end) {
  MotionPhase p;
  p.kind = MotionPhase::Kind::translation;
  p.direction = {0, 0, -1};
  p.final_speed = speed;
  p.start_time_s = start;
  p.end_time_s = end;
  return p;
}

double hertz_force(const Material& m, double r_star, double overlap) {
  return 4.0 / 3.0 * test::effective_youngs(m) * std::sqrt(r_star) * std::pow(overlap, 1.5);
}

TEST(MeshMotion, TranslatingPlateSqueezesSpheresToTheHertzForce) {
  const Material mat = test_material(0.5, 0.5, 0.0, 1e7);
  SimulationSettings s;
  s.materials = {mat};
  s.gravity_m_s2 = {};
  s.time_step_s = 2e-6;
  s.walls = {test::floor_plane()};
  for (int k = -1; k <= 1; ++k) s.particles.push_back(sphere({0.005 * k, 0.001 * k, kR}, kR));
  const double gap = 1e-4, overlap = 2e-5, speed = 0.01;
  MeshWallSettings lid = plate(0.03, 6, 2 * kR + gap);
  lid.motion = {press(speed, 0.0, (gap + 2 * overlap) / speed)};
  s.meshes = {lid};
  Simulation sim = test::make_simulation(s);
  sim.run_steps(14000);  // 7000 steps of travel, then the spheres settle between the plates
  // Each sphere sits between two planes with the same overlap on both sides.
  const double expected = 3.0 * hertz_force(mat, kR, overlap);
  EXPECT_NEAR(sim.mesh_loads()[0].force_n.z / expected, 1.0, 2e-3) << sim.mesh_loads()[0].force_n.z;
  EXPECT_NEAR(sim.wall_loads()[0].force_n.z / -expected, 1.0, 2e-3);
  EXPECT_NEAR(sim.mesh_motion(0)->pose().translation.z, -(gap + 2 * overlap), 1e-12);
  EXPECT_EQ(sim.mesh_loads()[0].contacts, 3u);
}

SimulationSettings servo_bed(double target_n) {
  const Material mat = test_material(0.5, 0.5, 0.0, 1e7);
  SimulationSettings s;
  s.materials = {mat};
  s.time_step_s = 5e-6;
  s.walls = {test::floor_plane()};
  const double m = test::sphere_mass(mat, kR);
  const double rest = kR - test::resting_overlap(test::effective_youngs(mat), kR, m * 9.81);
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) s.particles.push_back(sphere({0.0041 * i, 0.0041 * j, rest}, kR));
  MeshWallSettings lid = plate(0.03, 4, 2 * kR + 2e-4);
  MotionPhase servo;
  servo.kind = MotionPhase::Kind::servo;
  servo.direction = {0, 0, -1};
  servo.target_force_n = target_n;
  // Bed stiffness at 0.5 N is about 1.2e4 N/m: a time constant of about 5 ms, well above the
  // spheres' own period (under 1 ms), so the loop does not ring.
  servo.gain_m_s_per_n = 1.7e-2;
  servo.max_speed_m_s = 0.02;
  lid.motion = {servo};
  s.meshes = {lid};
  return s;
}

TEST(MeshMotion, ServoLidSettlesOnItsTargetForceAndHolds) {
  const double target = 0.5;
  Simulation sim = test::make_simulation(servo_bed(target));
  double first_touch = -1.0;
  for (int k = 0; k < 12000; ++k) {
    sim.step();
    if (first_touch < 0 && sim.mesh_loads()[0].contacts > 0) first_touch = sim.time_s();
  }
  ASSERT_GT(first_touch, 0.0);
  double worst = 0.0, mean = 0.0;
  const int hold = 6000;
  for (int k = 0; k < hold; ++k) {
    sim.step();
    const double f = sim.mesh_loads()[0].force_n.z;
    worst = std::max(worst, std::abs(f / target - 1.0));
    mean += f / hold;
  }
  EXPECT_EQ(sim.mesh_loads()[0].contacts, 9u);
  EXPECT_NEAR(mean / target, 1.0, 0.005);
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(std::abs(sim.mesh_motion(0)->servo_speed_m_s()), 1e-4);
}

TEST(MeshMotion, RestartContinuesAServoLidBitwise) {
  const auto path = std::filesystem::temp_directory_path() / "dem_mesh_motion_checkpoint.bin";
  Simulation original = test::make_simulation(servo_bed(0.5));
  original.run_steps(6000);  // touching, servo still moving
  ASSERT_GT(original.mesh_loads()[0].contacts, 0u);
  ASSERT_FALSE(write_checkpoint(original, path.string()).has_value());
  original.run_steps(2000);
  Simulation restarted = test::make_simulation(servo_bed(0.5));
  ASSERT_FALSE(read_checkpoint(path.string(), restarted).has_value());
  restarted.run_steps(2000);
  const RigidPose a = original.mesh_motion(0)->pose(), b = restarted.mesh_motion(0)->pose();
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
  EXPECT_EQ(original.mesh_loads()[0].force_n, restarted.mesh_loads()[0].force_n);
  std::filesystem::remove(path);
}

TEST(MeshMotion, PressThenTurnRollsTheSpheresRoundAtHalfTheLidRate) {
  // Spheres between a fixed floor and a lid moving at U roll without slip at U/2: under a lid
  // turning at Omega about the vertical axis they orbit at Omega/2.
  const Material mat = test_material(0.5, 0.5, 0.0, 1e7);
  SimulationSettings s;
  s.materials = {mat};
  s.gravity_m_s2 = {};
  s.time_step_s = 2e-6;
  s.walls = {test::floor_plane()};
  const double orbit = 0.01;
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 3.0;
    s.particles.push_back(sphere({orbit * std::cos(a), orbit * std::sin(a), kR}, kR));
  }
  const double gap = 1e-4, overlap = 2e-5, speed = 0.01, t_press = (gap + 2 * overlap) / speed;
  MeshWallSettings lid = plate(0.04, 8, 2 * kR + gap);
  MotionPhase turn;
  turn.kind = MotionPhase::Kind::rotation;
  turn.axis_point_m = {0, 0, 0};
  turn.direction = {0, 0, 1};
  turn.start_time_s = t_press + 0.01;  // let the squeeze settle first
  turn.ramp_time_s = 0.01;
  turn.final_speed = 5.0;
  lid.motion = {press(speed, 0.0, t_press), turn};
  s.meshes = {lid};
  Simulation sim = test::make_simulation(s);
  while (sim.time_s() < turn.start_time_s) sim.step();
  const double expected_n = 3.0 * hertz_force(mat, kR, overlap);
  EXPECT_NEAR(sim.mesh_loads()[0].force_n.z / expected_n, 1.0, 2e-3);
  std::size_t i0 = 0;  // the particle with id 0 (the store is re-sorted at rebuilds)
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (sim.particles().id[i] == 0) i0 = i;
  const double a0 = std::atan2(sim.particles().position[i0].y, sim.particles().position[i0].x);
  const double lid0 = sim.mesh_angle_rad(0);
  for (int k = 0; k < 40000; ++k) sim.step();  // about 0.37 rad of lid turn
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (sim.particles().id[i] == 0) i0 = i;
  const Vec3 x = sim.particles().position[i0];
  const double turned = std::atan2(x.y, x.x) - a0;
  const double lid_turned = sim.mesh_angle_rad(0) - lid0;
  ASSERT_GT(lid_turned, 0.3);
  EXPECT_NEAR(turned / (0.5 * lid_turned), 1.0, 0.02) << turned << " " << lid_turned;
  EXPECT_NEAR(norm(Vec3{x.x, x.y, 0}) / orbit, 1.0, 1e-3);  // stays on its circle
  EXPECT_NEAR(sim.mesh_loads()[0].force_n.z / expected_n, 1.0, 5e-3);  // turning keeps the load
}

}  // namespace
}  // namespace plowshare::dem
