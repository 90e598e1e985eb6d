// The energy ledger against closed-form losses: a normal impact loses (1 - e^2) of its kinetic
// energy to the dashpot, a sphere launched sliding loses 2/7 of it to friction before it rolls,
// and a rolling sphere stopped by cdt rolling resistance loses all of it to the rolling couple.
#include <gtest/gtest.h>

#include <cmath>

#include "DemTestSupport.h"

namespace plowshare::dem {
namespace {

using test::sphere;
using test::test_material;

constexpr double kR = 2e-3;
constexpr double kG = 9.81;

double kinetic(const Simulation& sim) {
  const EnergyReport e = sim.energies();
  return e.translational_j + e.rotational_j;
}

TEST(EnergyLedger, NormalImpactLosesOneMinusESquaredToTheDashpot) {
  for (double e : {0.3, 0.7}) {
    SimulationSettings s;
    s.materials = {test_material(e, 0.0, 0.0, 1e8)};
    s.models.damping = DampingModel::restitution_exact;
    s.energy_ledger = true;
    s.gravity_m_s2 = {};
    s.walls = {test::floor_plane()};
    const double v0 = 0.5;
    s.particles = {sphere({0, 0, kR * 1.001}, kR, {0, 0, -v0})};
    s.time_step_s = 1e-7;
    Simulation sim = test::make_simulation(s);
    const double m = test::sphere_mass(s.materials[0], kR);
    for (int k = 0; k < 20000 && !(sim.particles().velocity[0].z > 0 && sim.wall_contacts() == 0); ++k)
      sim.step();
    ASSERT_EQ(sim.wall_contacts(), 0u);
    const EnergyLedger& l = sim.energy_ledger();
    EXPECT_NEAR(l.normal_damping_j / (0.5 * m * v0 * v0 * (1 - e * e)), 1.0, 0.01) << e;
    EXPECT_EQ(l.tangential_j, 0.0);
    EXPECT_EQ(l.wall_work_j, 0.0);  // a fixed floor does no work
  }
}

TEST(EnergyLedger, SlidingSphereLosesTwoSeventhsToFrictionBeforeItRolls) {
  // v0 sliding without spin ends rolling at 5/7 v0: kinetic energy 5/7 of the start, so 2/7 of
  // it went into friction (solid sphere, I = 2/5 m R^2).
  Simulation sim =
      test::resting_sphere(test_material(0.5, 0.3, 0.0, 1e8), RollingModel::none, kR, true).sim;
  const double v0 = 0.5;
  sim.mutable_particles().velocity[0] = {v0, 0, 0};
  const double k0 = kinetic(sim);
  const EnergyLedger before = sim.energy_ledger();
  sim.run_steps(40000);  // 0.08 s; rolling from 2 v0 / (7 mu g) = 0.049 s on
  const EnergyLedger& l = sim.energy_ledger();
  const double friction = l.tangential_j - before.tangential_j;
  EXPECT_NEAR(friction / (2.0 / 7.0 * k0), 1.0, 0.01);
  EXPECT_NEAR((k0 - kinetic(sim)) / friction, 1.0, 0.01);
}

TEST(EnergyLedger, CdtRollingTakesTheRollingSpheresEnergy) {
  // Rolling at v0 with cdt resistance: the couple Crr m g R decelerates it to rest over
  // v0^2 / (2 a) with a = 5/7 Crr g; its work is the kinetic energy 7/10 m v0^2, and friction
  // (no slip) takes almost nothing.
  const double crr = 0.1;
  auto rs = test::resting_sphere(test_material(0.5, 0.5, crr, 1e8), RollingModel::cdt, kR, true);
  Simulation& sim = rs.sim;
  const double v0 = 0.1;
  ParticleStore& p = sim.mutable_particles();
  p.velocity[0] = {v0, 0, 0};
  p.omega[0] = {0, v0 / rs.lever_m, 0};  // no slip at the contact point
  const double k0 = kinetic(sim);
  const EnergyLedger before = sim.energy_ledger();
  const double stop_s = v0 / (5.0 / 7.0 * crr * kG);
  sim.run_steps(std::uint64_t(1.5 * stop_s / sim.time_step_s()));
  const EnergyLedger& l = sim.energy_ledger();
  EXPECT_LT(kinetic(sim), 1e-3 * k0);
  const double rolling = l.rolling_j - before.rolling_j;
  EXPECT_NEAR(rolling / k0, 1.0, 0.02);
  EXPECT_LT(std::abs(l.tangential_j - before.tangential_j), 0.02 * k0);
}

TEST(EnergyLedgerThreaded, DrumWithClumpsAndSpheresBalancesItsWork) {
  // A turning drum (analytic cylinder wall) of spheres and corn-starch clumps, on two threads:
  // the drum's work is the change of the bed's energy plus what the contacts took, so the
  // clumps' member contacts and the wall's own turning are accounted for.
  SimulationSettings s = test::turning_drum_bed(60, 25);
  s.models.rolling = RollingModel::cdt;
  s.energy_ledger = true;
  // The safe limit, Hertz time / 20. The ledger is first order in the step (the dashpot's power
  // is taken at the half-step velocity): 0.77 % out here, 0.37 % at half the step, 3 % at 1e-5 s.
  s.time_step_s = 2.5e-6;
  Simulation sim = test::make_simulation(s);
  const double e0 = sim.energies().total_j();
  sim.run_steps(80000);  // 0.2 s: the bed falls in; the drum reaches 20 rad/s in 0.01 s
  const EnergyLedger& l = sim.energy_ledger();
  const double gain = sim.energies().total_j() - e0;
  ASSERT_GT(l.wall_work_j, 0.0);
  EXPECT_GT(l.absorbed_j(), 0.3 * l.wall_work_j);
  EXPECT_NEAR((gain + l.absorbed_j()) / l.wall_work_j, 1.0, 0.01)
      << "gain " << gain << " damping " << l.normal_damping_j << " tangential " << l.tangential_j
      << " rolling " << l.rolling_j;
}

}  // namespace
}  // namespace plowshare::dem
