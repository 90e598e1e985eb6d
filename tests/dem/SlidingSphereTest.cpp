#include <gtest/gtest.h>

#include <cmath>

#include "DemTestSupport.h"

namespace plowshare::dem {
namespace {

using test::sphere;
using test::test_material;

constexpr double kR = 2e-3;
constexpr double kG = 9.81;

test::RestingSphere resting_sphere(const Material& m, RollingModel rolling) {
  return test::resting_sphere(m, rolling, kR);
}

TEST(SlidingSphere, SwitchesToRollingAtFiveSeventhsAtTheTheoreticalTime) {
  const double mu = 0.3;
  const double v0 = 0.5;
  auto rs = resting_sphere(test_material(0.5, mu, 0.0, 1e8), RollingModel::none);
  Simulation& sim = rs.sim;
  sim.mutable_particles().velocity[0] = {v0, 0, 0};
  const double t0 = sim.time_s();
  double prev_slip = v0, prev_t = t0, prev_v = v0;
  double t_roll = -1.0, v_roll = 0.0;
  for (int k = 0; k < 200000 && t_roll < 0; ++k) {
    sim.step();
    const auto& p = sim.particles();
    const double slip = p.velocity[0].x - p.omega[0].y * rs.lever_m;
    if (slip <= 0.0) {
      const double f = prev_slip / (prev_slip - slip);
      t_roll = prev_t + f * (sim.time_s() - prev_t) - t0;
      v_roll = prev_v + f * (p.velocity[0].x - prev_v);
    }
    prev_slip = slip;
    prev_t = sim.time_s();
    prev_v = p.velocity[0].x;
  }
  const double t_theory = 2.0 * v0 / (7.0 * mu * kG);
  ASSERT_GT(t_roll, 0.0);
  EXPECT_NEAR(t_roll / t_theory, 1.0, 0.01);
  EXPECT_NEAR(v_roll / (5.0 / 7.0 * v0), 1.0, 0.01);
}

// Rolls a sphere from v0 and returns the distance to the first stop.
double stopping_distance(Simulation& sim, double v0, double lever) {
  auto& p = sim.mutable_particles();
  p.velocity[0] = {v0, 0, 0};
  p.omega[0] = {0, v0 / lever, 0};
  const double x0 = sim.particles().position[0].x;
  double prev_x = x0, prev_v = v0;
  for (int k = 0; k < 2000000; ++k) {
    sim.step();
    const auto& q = sim.particles();
    if (q.velocity[0].x <= 0.0) {
      const double f = prev_v / (prev_v - q.velocity[0].x);
      return prev_x + f * (q.position[0].x - prev_x) - x0;
    }
    prev_x = q.position[0].x;
    prev_v = q.velocity[0].x;
  }
  return -1.0;
}

// Rolling without slip under a resisting couple M: (m rho^2 + I) dw/dt = -M with v = w rho,
// so a = M rho / (m rho^2 + I) and s = v0^2 / (2 a).
double predicted_distance(const Material& m, double couple, double rho, double v0) {
  const double mass = test::sphere_mass(m, kR);
  const double inertia = 0.4 * mass * kR * kR;
  const double a = couple * rho / (mass * rho * rho + inertia);
  return v0 * v0 / (2.0 * a);
}

// Stopping distance of a sphere rolled from 0.1 m/s on the floor with Crr 0.1, over the one the
// model's resisting couple Crr m g * lever predicts; `full_radius` picks lever R, else the
// centre-to-contact distance.
double stopping_over_predicted(RollingModel model, bool full_radius) {
  const double crr = 0.1, v0 = 0.1;
  const Material m = test_material(0.5, 0.8, crr, 1e8);
  auto rs = resting_sphere(m, model);
  const double s = stopping_distance(rs.sim, v0, rs.lever_m);
  const double weight = test::sphere_mass(m, kR) * kG;
  const double lever = full_radius ? kR : rs.lever_m;
  return s / predicted_distance(m, crr * weight * lever, rs.lever_m, v0);
}

TEST(RollingResistance, ConstantTorqueStoppingDistanceMatchesModel) {
  // The paper's engine applies Crr |F_n| at the contact point: lever = centre to contact.
  EXPECT_NEAR(stopping_over_predicted(RollingModel::constant_torque, false), 1.0, 0.02);
}

TEST(RollingResistance, EpsdStoppingDistanceMatchesModel) {
  // The plastic limit is Crr R* |F_n| with R* = R against a wall.
  EXPECT_NEAR(stopping_over_predicted(RollingModel::epsd, true), 1.0, 0.02);
}

TEST(RollingResistance, CdtStoppingDistanceMatchesModel) {
  // LIGGGHTS cdt against a wall: Crr F_el R, no gate.
  EXPECT_NEAR(stopping_over_predicted(RollingModel::cdt, true), 1.0, 0.02);
}

TEST(RollingResistance, CdtAgainstAWallUsesTheElasticForceAndTheFullRadius) {
  // Deeply pressed (delta = 5 % of R, so R and R - delta/2 differ by 2.5 %) and approaching
  // (the dashpot adds to |F_n| but not to cdt's force); spin has a part along the normal, which
  // cdt drops from the couple but keeps in |w|.
  const double crr = 0.2, delta = 0.05 * kR, vn = 0.05;
  const Material m = test_material(0.5, 0.0, crr, 1e8);
  SimulationSettings s;
  s.materials = {m};
  s.models.rolling = RollingModel::cdt;
  s.gravity_m_s2 = {};
  s.walls = {test::floor_plane()};
  const Vec3 w{0, 30, 40};
  s.particles = {sphere({0, 0, kR - delta}, kR, {0, 0, -vn}, w)};
  s.time_step_s = 1e-10;
  Simulation sim = test::make_simulation(s);
  sim.step();
  const double f_el = 4.0 / 3.0 * test::effective_youngs(m) * std::sqrt(kR) * std::pow(delta, 1.5);
  // Couple -Crr F_el R w/|w| without its z part: (0, -Crr F_el R 30/50, 0).
  EXPECT_NEAR(sim.particles().torque[0].y / (-crr * f_el * kR * 30.0 / 50.0), 1.0, 1e-3);
  EXPECT_NEAR(sim.particles().torque[0].z, 0.0, 1e-9 * crr * f_el * kR);
}

// Two pressed spheres on the x axis, frictionless, spinning about y at omega_i and omega_j.
// Returns the y torque on the first after one step.
Vec3 pair_spin_torques(RollingModel rolling, Vec3 omega_i, Vec3 omega_j, double overlap_m,
                       Vec3* torque_j = nullptr) {
  const Material m = test_material(0.5, 0.0, 0.2, 1e8);
  SimulationSettings s;
  s.materials = {m};
  s.models.rolling = rolling;
  s.models.constant_torque.wait_collision_time = false;
  s.gravity_m_s2 = {};
  // Approaching: the dashpot adds to |F_n|, not to cdt's elastic force.
  s.particles = {sphere({0, 0, 0}, kR, {0.02, 0, 0}, omega_i),
                 sphere({2 * kR - overlap_m, 0, 0}, kR, {-0.02, 0, 0}, omega_j)};
  s.time_step_s = 1e-10;
  Simulation sim = test::make_simulation(s);
  sim.step();
  if (torque_j) *torque_j = sim.particles().torque[1];
  return sim.particles().torque[0];
}
double pair_spin_torque(RollingModel rolling, double omega_i, double omega_j, double overlap_m) {
  return pair_spin_torques(rolling, {0, omega_i, 0}, {0, omega_j, 0}, overlap_m).y;
}

TEST(RollingResistance, CdtResistsTheRelativeSpinWithTheEffectiveRadius) {
  const double overlap = 2e-6, crr = 0.2;
  // E* = E / (2 (1 - nu^2)), R* = R / 2, F_el = 4/3 E* sqrt(R*) overlap^1.5.
  const double e_star = 1e8 / (2.0 * (1 - 0.09));
  const double r_star = 0.5 * kR;
  const double f_el = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(overlap, 1.5);
  // Counter-rotating (the pair rolls on itself): the couple is Crr F_el R*, against omega_i.
  EXPECT_NEAR(pair_spin_torque(RollingModel::cdt, 50, -50, overlap) / (-crr * f_el * r_star), 1.0,
              1e-3);
  // Turning together is no relative spin for cdt...
  EXPECT_NEAR(pair_spin_torque(RollingModel::cdt, 50, 50, overlap), 0.0, 1e-6 * crr * f_el * r_star);
  // ...but the paper engine's direction, from the surface velocities, resists it with about
  // Crr |F_n| R (its lever is centre to contact point, |F_n| includes the dashpot).
  EXPECT_LT(pair_spin_torque(RollingModel::constant_torque, 50, 50, overlap), -1.5 * crr * f_el * r_star);
  // The couple on j is the opposite one; spin along the normal (x) counts in |w| only.
  Vec3 on_j;
  const Vec3 on_i = pair_spin_torques(RollingModel::cdt, {30, 40, 0}, {-30, -40, 0}, overlap, &on_j);
  EXPECT_NEAR(on_i.y / (-crr * f_el * r_star * 0.8), 1.0, 1e-3);
  EXPECT_NEAR(on_i.x, 0.0, 1e-9 * crr * f_el * r_star);
  EXPECT_NEAR(on_j.y / -on_i.y, 1.0, 1e-9);
}

TEST(RollingResistance, ConstantTorqueWaitsForTheCollisionTime) {
  // Fresh contact: within the gate the spin is not resisted.
  const Material m = test_material(0.5, 0.0, 0.3, 1e8);
  SimulationSettings s;
  s.materials = {m};
  s.gravity_m_s2 = {};
  s.walls = {test::floor_plane()};
  s.particles = {sphere({0, 0, kR * 0.999}, kR, {}, {0, 100, 0})};
  s.time_step_s = 1e-7;
  Simulation sim = test::make_simulation(s);
  sim.step();
  EXPECT_EQ(sim.particles().torque[0].y, 0.0);
}

}  // namespace
}  // namespace plowshare::dem
