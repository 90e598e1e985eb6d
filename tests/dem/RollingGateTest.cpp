// The constant-torque rolling resistance switches on after DEM-Engine's collision-time
// estimate, t = pi sqrt(m* / (k (1 - d^2))) with k = 4/3 E* R*^{1/4} and d^2 = 5/4 beta^2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/MaterialTable.h"
#include "dem/RollingResistance.h"

using namespace plowshare::dem;

TEST(RollingGate, SwitchesOnAtDemEnginesCollisionTime) {
  const double E = 5.2e5, nu = 0.3, e = 0.5;
  const double E_star = 1.0 / (2.0 * (1.0 - nu * nu) / E);
  const double r_star = 0.001, m_star = 0.5 * 2200.0 * 4.0 / 3.0 * std::numbers::pi * 8e-9;
  const double ln_e = std::log(e);
  const double beta = ln_e / std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
  const double k = 4.0 / 3.0 * E_star * std::pow(r_star, 0.25);
  const double t_gate = std::numbers::pi * std::sqrt(m_star / (k * (1.0 - 1.25 * beta * beta)));
  // The coefficients as the engine derives them from the material (not rebuilt here).
  Material mat;
  mat.name = "soda";
  mat.youngs_modulus_pa = E;
  mat.poisson_ratio = nu;
  mat.density_kg_m3 = 2200.0;
  mat.restitution = e;
  mat.friction = 0.5;
  mat.rolling_resistance = 0.3;
  auto table = MaterialTable::create({mat}, {}, {}, DampingModel::restitution_paper);
  ASSERT_TRUE(table) << table.error();
  const PairCoefficients c = table->particle_pair(0, 0);
  const ConstantTorqueRollingParams on;
  const Vec3 rolling{1.0, 0.0, 0.0};
  EXPECT_EQ(norm(ConstantTorqueRolling::torque_only_force(c, on, 10.0, 0.99 * t_gate, r_star, m_star, rolling)), 0.0);
  const Vec3 f = ConstantTorqueRolling::torque_only_force(c, on, 10.0, 1.01 * t_gate, r_star, m_star, rolling);
  EXPECT_NEAR(f.x, 0.3 * 10.0, 1e-12);  // Crr |F_n| along the rolling velocity
  ConstantTorqueRollingParams off;
  off.wait_collision_time = false;
  EXPECT_NEAR(ConstantTorqueRolling::torque_only_force(c, off, 10.0, 0.0, r_star, m_star, rolling).x, 3.0, 1e-12);
  EXPECT_NEAR(t_gate, 7.7e-5, 0.5e-5);  // far shorter than a real impact (~1 ms)
}
