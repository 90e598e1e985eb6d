#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string_view>

#include "dem/ClumpInsertion.h"
#include "dem/InflowSource.h"
#include "dem/RandomFill.h"
#include "dem/Simulation.h"

namespace plowshare::dem::test {

inline Material test_material(double e = 0.5, double mu = 0.5, double crr = 0.0,
                              double youngs_pa = 1e7) {
  Material m;
  m.name = "test";
  m.youngs_modulus_pa = youngs_pa;
  m.poisson_ratio = 0.3;
  m.density_kg_m3 = 2500.0;
  m.restitution = e;
  m.friction = mu;
  m.rolling_resistance = crr;
  return m;
}

inline double effective_youngs(const Material& m) {
  return m.youngs_modulus_pa / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
}

inline double sphere_mass(const Material& m, double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r * m.density_kg_m3;
}

inline WallSettings floor_plane(double z = 0.0) {
  WallSettings w;
  w.name = "floor";
  w.shape = WallShape::plane;
  w.point_m = {0, 0, z};
  w.normal = {0, 0, 1};
  return w;
}

// A capped cylinder named "drum" along +y from `axis_start` (caps on; no rotation).
inline WallSettings y_axis_drum(Vec3 axis_start, double radius_m, double length_m) {
  WallSettings w;
  w.name = "drum";
  w.shape = WallShape::cylinder;
  w.axis_start_m = axis_start;
  w.axis_direction = {0, 1, 0};
  w.radius_m = radius_m;
  w.length_m = length_m;
  return w;
}

inline ParticleSpec sphere(Vec3 x, double r, Vec3 v = {}, Vec3 w = {}) {
  ParticleSpec s;
  s.position_m = x;
  s.radius_m = r;
  s.velocity_m_s = v;
  s.omega_rad_s = w;
  return s;
}

// A test on more than one thread must be in a suite named "...Threaded": ctest then runs it
// alone (tests/CMakeLists.txt), since beside another test its barriers wait on a descheduled
// thread.
inline void expect_threaded_suite(int threads) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (threads <= 1 || info == nullptr) return;
  EXPECT_TRUE(std::string_view(info->test_suite_name()).ends_with("Threaded"))
      << info->test_suite_name() << "." << info->name() << " runs " << threads
      << " threads: its suite's name must end in \"Threaded\"";
}

// Tests run on one thread unless they say otherwise: tiny systems gain nothing from more, and a
// busy 2-core machine makes barriers slow.
inline Simulation make_simulation(SimulationSettings s) {
  if (s.threads <= 0) s.threads = 1;
  expect_threaded_suite(s.threads);
  auto sim = Simulation::create(s);
  EXPECT_TRUE(sim.ok()) << sim.error();
  return std::move(sim).value();
}

// Static Hertz overlap of a sphere of mass m resting on a plane under gravity g.
inline double resting_overlap(double e_star, double r, double weight_n) {
  return std::pow(3.0 * weight_n / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
}

struct RestingSphere {
  Simulation sim;
  double lever_m;  // centre to contact point
};

// A sphere of radius r resting on the floor z = 0 at its static overlap (exact-restitution
// damping, g 9.81, dt 2e-6 s), its contact 2000 steps old: past the rolling gate.
inline RestingSphere resting_sphere(const Material& m, RollingModel rolling, double r,
                                    bool energy_ledger = false) {
  SimulationSettings s;
  s.materials = {m};
  s.models.rolling = rolling;
  s.models.damping = DampingModel::restitution_exact;
  s.energy_ledger = energy_ledger;
  s.walls = {floor_plane()};
  const double delta = resting_overlap(effective_youngs(m), r, sphere_mass(m, r) * 9.81);
  s.particles = {sphere({0, 0, r - delta}, r)};
  s.time_step_s = 2e-6;
  Simulation sim = make_simulation(s);
  sim.run_steps(2000);
  return {std::move(sim), r - 0.5 * delta};
}

}  // namespace plowshare::dem::test

namespace plowshare::dem::test {

inline WallSettings box_wall(Vec3 lo, Vec3 hi, bool open_top) {
  WallSettings w;
  w.name = "box";
  w.shape = WallShape::box;
  w.min_m = lo;
  w.max_m = hi;
  w.open_faces[5] = open_top;
  return w;
}

}  // namespace plowshare::dem::test

namespace plowshare::dem::test {

// A small drum (radius and length 10 mm, axis y through the origin) that reaches 20 rad/s in
// 0.01 s, filled at random with `spheres` spheres of radius 0.8 to 1 mm and then `clumps` corn
// starch grains of 2.4 mm; material e 0.5, mu 0.5, Crr 0.2, E 1e7 Pa; two threads even for so few.
inline SimulationSettings turning_drum_bed(std::size_t spheres, std::size_t clumps) {
  SimulationSettings s;
  s.materials = {test_material(0.5, 0.5, 0.2, 1e7)};
  WallSettings drum = y_axis_drum({0, 0, 0}, 0.01, 0.01);
  drum.rotation = RotationProfile{{0, 0, 0}, {0, 1, 0}, 0.01, 20.0, 0.0};
  s.walls = {drum};
  RandomFillSettings f;
  f.region.shape = Region::Shape::cylinder;
  f.region.axis_start_m = drum.axis_start_m;
  f.region.axis_direction = drum.axis_direction;
  f.region.radius_m = drum.radius_m;
  f.region.length_m = drum.length_m;
  f.min_radius_m = 0.8e-3;
  f.max_radius_m = 1e-3;
  f.target_count = spheres;
  s.particles = random_fill(f).value();
  if (clumps > 0) {
    s.clump_templates = {corn_starch_clump(2.4e-3).value()};
    f.target_count = clumps;
    f.seed = 8;
    s.clumps = random_clump_fill(f, s.clump_templates[0], ClumpSpec{}, s.particles).value();
  }
  s.threads = 2;
  s.min_particles_per_thread = 1;
  return s;
}

}  // namespace plowshare::dem::test

namespace plowshare::dem::test {

// An open box (40 x 40 mm, 100 mm high) fed by an inflow of spheres of 0.9 to 1 mm falling at
// 0.3 m/s from 30-35 mm up; material e 0.5, mu 0.5, Crr 0.2, E 1e7 Pa.
struct FillingBox {
  SimulationSettings settings;
  InflowSettings inflow;
};
inline FillingBox filling_box(double mass_rate_kg_s) {
  FillingBox b;
  SimulationSettings& s = b.settings;
  s.materials = {test_material(0.5, 0.5, 0.2, 1e7)};
  s.walls = {box_wall({-0.02, -0.02, 0}, {0.02, 0.02, 0.1}, true)};
  s.expected_min_radius_m = 0.9e-3;
  s.expected_max_radius_m = 1e-3;
  s.time_step_s = 1e-5;
  InflowSettings& in = b.inflow;
  in.region.min_m = {-0.015, -0.015, 0.03};
  in.region.max_m = {0.015, 0.015, 0.035};
  in.mass_rate_kg_s = mass_rate_kg_s;
  in.min_radius_m = 0.9e-3;
  in.max_radius_m = 1e-3;
  in.velocity_m_s = {0, 0, -0.3};
  return b;
}

// A per-particle field in id order, so that runs sorted differently compare row by row.
inline std::vector<Vec3> by_id(const ParticleStore& p, const std::vector<Vec3>& field) {
  std::vector<Vec3> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[p.id[i]] = field[i];
  return out;
}

}  // namespace plowshare::dem::test
