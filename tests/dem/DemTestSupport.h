#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

inline ParticleSpec sphere(Vec3 x, double r, Vec3 v = {}, Vec3 w = {}) {
  ParticleSpec s;
  s.position_m = x;
  s.radius_m = r;
  s.velocity_m_s = v;
  s.omega_rad_s = w;
  return s;
}

// Tests run on one thread unless they say otherwise: tiny systems gain nothing from more, and a
// busy 2-core machine makes barriers slow.
inline Simulation make_simulation(SimulationSettings s) {
  if (s.threads <= 0) s.threads = 1;
  auto sim = Simulation::create(s);
  EXPECT_TRUE(sim.ok()) << sim.error();
  return std::move(sim).value();
}

// Static Hertz overlap of a sphere of mass m resting on a plane under gravity g.
inline double resting_overlap(double e_star, double r, double weight_n) {
  return std::pow(3.0 * weight_n / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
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
