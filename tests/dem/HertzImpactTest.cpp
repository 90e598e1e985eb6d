#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "DemTestSupport.h"
#include "dem/RestitutionDamping.h"

namespace plowshare::dem {
namespace {

using test::effective_youngs;
using test::sphere;
using test::sphere_mass;
using test::test_material;

struct ImpactResult {
  double restitution = 0.0;
  double contact_time_s = 0.0;
  double peak_force_n = 0.0;
};

constexpr double kRadius = 1e-3;

// Sphere hits a plane normally at speed v (no gravity).
ImpactResult sphere_plane(DampingModel damping, double e, double v) {
  SimulationSettings s;
  s.materials = {test_material(e, 0.5)};
  s.models.damping = damping;
  s.gravity_m_s2 = {};
  s.walls = {test::floor_plane()};
  s.particles = {sphere({0, 0, kRadius * 1.0001}, kRadius, {0, 0, -v})};
  const Material& m = s.materials[0];
  s.time_step_s = hertz_contact_time_s(m, 2.0 * kRadius, v) / 2000.0;
  Simulation sim = test::make_simulation(s);
  ImpactResult r;
  int steps_in_contact = 0;
  for (int k = 0; k < 100000; ++k) {
    sim.step();
    if (sim.wall_contacts() > 0) {
      ++steps_in_contact;
      r.peak_force_n = std::max(r.peak_force_n, norm(sim.wall_loads()[0].force_n));
    } else if (steps_in_contact > 0) {
      break;
    }
  }
  r.contact_time_s = steps_in_contact * sim.time_step_s();
  r.restitution = sim.particles().velocity[0].z / v;
  return r;
}

// Two spheres of radii r1, r2 meet head-on at relative speed v (no gravity), with the batch
// law in the given precision.
ImpactResult sphere_sphere(DampingModel damping, double e, double v, double r1, double r2,
                           LawPrecision precision = LawPrecision::double_precision) {
  SimulationSettings s;
  s.materials = {test_material(e, 0.5)};
  s.models.damping = damping;
  s.models.precision = precision;
  s.gravity_m_s2 = {};
  const double m1 = sphere_mass(s.materials[0], r1);
  const double m2 = sphere_mass(s.materials[0], r2);
  // Zero total momentum.
  const double v1 = v * m2 / (m1 + m2);
  const double v2 = -v * m1 / (m1 + m2);
  s.particles = {sphere({0, 0, 0}, r1, {v1, 0, 0}), sphere({(r1 + r2) * 1.0001, 0, 0}, r2, {v2, 0, 0})};
  s.time_step_s = hertz_contact_time_s(s.materials[0], std::min(r1, r2), v) / 2000.0;
  Simulation sim = test::make_simulation(s);
  ImpactResult r;
  int steps_in_contact = 0;
  for (int k = 0; k < 100000; ++k) {
    sim.step();
    if (sim.particle_contacts() > 0) {
      ++steps_in_contact;
      const auto& p = sim.particles();
      for (std::size_t i = 0; i < 2; ++i) r.peak_force_n = std::max(r.peak_force_n, norm(p.force[i]));
    } else if (steps_in_contact > 0) {
      break;
    }
  }
  const auto& p = sim.particles();
  const std::size_t a = p.id[0] == 0 ? 0 : 1;
  const std::size_t b = 1 - a;
  r.contact_time_s = steps_in_contact * sim.time_step_s();
  r.restitution = (p.velocity[b].x - p.velocity[a].x) / v;
  return r;
}

// Hertz theory: delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5}, t = 2.9432 delta_max / v,
// F_max = 4/3 E* sqrt(R*) delta_max^{3/2}.
void expect_hertz(const ImpactResult& r, double e_star, double r_star, double m_star, double v) {
  const double dmax = std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  const double t = 2.9432 * dmax / v;
  const double f = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(dmax, 1.5);
  EXPECT_NEAR(r.contact_time_s / t, 1.0, 0.02);
  EXPECT_NEAR(r.peak_force_n / f, 1.0, 0.02);
  EXPECT_NEAR(r.restitution, 1.0, 1e-3);
}

TEST(HertzImpact, UndampedSpherePlaneMatchesHertzTimeAndPeakForce) {
  const Material m = test_material();
  for (double v : {0.1, 1.0}) {
    const auto r = sphere_plane(DampingModel::none, 1.0, v);
    // E* of the pair: both bodies have the same material.
    expect_hertz(r, 1.0 / (2.0 * (1 - 0.09) / m.youngs_modulus_pa), kRadius,
                 sphere_mass(m, kRadius), v);
  }
}

TEST(HertzImpact, UndampedUnequalSpheresMatchHertzTimeAndPeakForce) {
  const Material m = test_material();
  const double r1 = 1e-3, r2 = 1.5e-3;
  const double m1 = sphere_mass(m, r1), m2 = sphere_mass(m, r2);
  const auto r = sphere_sphere(DampingModel::none, 1.0, 0.5, r1, r2);
  expect_hertz(r, effective_youngs(m), r1 * r2 / (r1 + r2), m1 * m2 / (m1 + m2), 0.5);
}

TEST(HertzImpact, ExactModeReboundsWithSetRestitutionAtAnySpeed) {
  for (double e : {0.3, 0.5, 0.9}) {
    for (double v : {0.05, 0.5, 3.0}) {
      const auto plane = sphere_plane(DampingModel::restitution_exact, e, v);
      EXPECT_NEAR(plane.restitution / e, 1.0, 0.01) << "plane e=" << e << " v=" << v;
      const auto pair = sphere_sphere(DampingModel::restitution_exact, e, v, 1e-3, 1e-3);
      EXPECT_NEAR(pair.restitution / e, 1.0, 0.01) << "pair e=" << e << " v=" << v;
    }
  }
}

// The force law in float (MixedPrecisionBatchLaw.h), and the whole law in float with its
// levers (SinglePrecisionBatchLaw.h), meet the same bounds: Hertz time and peak force within
// 2 %, the exact mode's restitution within 1 % at every speed; and each rebounds as the double
// law does to within a few float roundings summed over the impact's steps.
TEST(HertzImpact, ReducedPrecisionPairsMatchHertzAndTheDoubleLaw) {
  const Material m = test_material();
  const double r1 = 1e-3, r2 = 1.5e-3;
  const double m1 = sphere_mass(m, r1), m2 = sphere_mass(m, r2);
  for (LawPrecision precision : {LawPrecision::mixed, LawPrecision::single}) {
    const char* name = precision == LawPrecision::mixed ? "mixed" : "float";
    const auto undamped = sphere_sphere(DampingModel::none, 1.0, 0.5, r1, r2, precision);
    expect_hertz(undamped, effective_youngs(m), r1 * r2 / (r1 + r2), m1 * m2 / (m1 + m2), 0.5);
    double worst_e = 0.0, worst_f = 0.0;
    for (double e : {0.3, 0.5, 0.9}) {
      for (double v : {0.05, 0.5, 3.0}) {
        const auto reduced = sphere_sphere(DampingModel::restitution_exact, e, v, 1e-3, 1e-3, precision);
        const auto full = sphere_sphere(DampingModel::restitution_exact, e, v, 1e-3, 1e-3);
        EXPECT_NEAR(reduced.restitution / e, 1.0, 0.01) << name << " e=" << e << " v=" << v;
        worst_e = std::max(worst_e, std::abs(reduced.restitution / full.restitution - 1.0));
        worst_f = std::max(worst_f, std::abs(reduced.peak_force_n / full.peak_force_n - 1.0));
        EXPECT_NEAR(reduced.restitution / full.restitution, 1.0, 1e-5) << name << " e=" << e << " v=" << v;
        EXPECT_NEAR(reduced.peak_force_n / full.peak_force_n, 1.0, 1e-5) << name << " e=" << e << " v=" << v;
        EXPECT_NEAR(reduced.contact_time_s / full.contact_time_s, 1.0, 1e-3) << name << " e=" << e << " v=" << v;
      }
    }
    std::printf("  %s law against double: restitution within %.2g, peak force within %.2g\n", name, worst_e,
                worst_f);
  }
}

// The paper's law, integrated here independently in physical units (semi-implicit Euler at a
// very fine step) for a sphere of radius R and mass m on a plane.
double predicted_paper_restitution(double e) {
  const Material m = test_material(e);
  const double e_star = 1.0 / (2.0 * (1 - 0.09) / m.youngs_modulus_pa);
  const double mass = sphere_mass(m, kRadius);
  const double ln_e = std::log(e);
  const double beta = ln_e / std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
  const double v0 = 1.0;
  double x = 0.0, v = v0;
  const double h = hertz_contact_time_s(m, 2 * kRadius, v0) / 2e5;
  do {
    const double sn = 2.0 * e_star * std::sqrt(kRadius * x);
    const double f = 2.0 / 3.0 * sn * x - 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * mass) * v;
    v -= h * f / mass;
    x += h * v;
  } while (x > 0.0);
  return -v / v0;
}

TEST(HertzImpact, PaperModeReboundsWithThePredictedRestitution) {
  for (double e : {0.3, 0.5, 0.9}) {
    const double predicted = predicted_paper_restitution(e);
    for (double v : {0.1, 2.0}) {
      const auto r = sphere_plane(DampingModel::restitution_paper, e, v);
      EXPECT_NEAR(r.restitution / predicted, 1.0, 0.005) << "e=" << e << " v=" << v;
    }
    // Measured finding (docs/dem-contact-models.md): with the unclamped normal force the
    // paper's law rebounds with the input e to about 1e-5 under Hertz.
    EXPECT_NEAR(predicted, e, 1e-4) << e;
  }
}

TEST(HertzImpact, ExactModeSolverAgreesWithThePaperLawUnderHertz) {
  for (double e : {0.1, 0.3, 0.5, 0.9}) {
    EXPECT_NEAR(exact_damping_factor(e) / paper_damping_factor(e), 1.0, 1e-4) << e;
    EXPECT_NEAR(hertz_restitution_for_damping(exact_damping_factor(e)), e, 1e-6) << e;
  }
  // A wrong damping factor is seen: doubling it changes the rebound a lot.
  EXPECT_LT(hertz_restitution_for_damping(2.0 * paper_damping_factor(0.5)), 0.3);
}

// Linear momentum with either law precision; angular momentum too where no rolling torque acts
// (the constant-torque model's force pair is not central, so it turns the pair as a whole):
// the mixed law takes its torques' levers in double for this, the float law does not.
TEST(HertzImpact, ObliqueImpactConservesMomentum) {
  for (LawPrecision precision :
       {LawPrecision::double_precision, LawPrecision::mixed, LawPrecision::single}) {
    for (RollingModel rolling : {RollingModel::constant_torque, RollingModel::none}) {
      SimulationSettings s;
      s.materials = {test_material(0.5, 0.4, 0.2)};
      s.models.precision = precision;
      s.models.rolling = rolling;
      s.gravity_m_s2 = {};
      s.particles = {sphere({0, 0, 0}, 1e-3, {0.3, 0.1, 0}, {0, 0, 50}),
                     sphere({2.4e-3, 0.8e-3, 0.2e-3}, 1.4e-3, {-0.4, 0, 0.05}, {10, 0, 0})};
      s.time_step_s = 2e-7;
      Simulation sim = test::make_simulation(s);
      auto momentum = [&]() {
        Vec3 p{};
        for (std::size_t i = 0; i < 2; ++i) p += sim.particles().mass[i] * sim.particles().velocity[i];
        return p;
      };
      auto angular_momentum = [&]() {
        const ParticleStore& p = sim.particles();
        Vec3 l{};
        for (std::size_t i = 0; i < 2; ++i)
          l += p.mass[i] * cross(p.position[i], p.velocity[i]) + (1.0 / p.inv_inertia[i]) * p.omega[i];
        return l;
      };
      const Vec3 before = momentum();
      const Vec3 l_before = angular_momentum();
      std::size_t contact_steps = 0;
      for (int k = 0; k < 40000; ++k) {
        sim.step();
        contact_steps += sim.particle_contacts();
      }
      const char* name = precision == LawPrecision::double_precision ? "double"
                         : precision == LawPrecision::mixed          ? "mixed"
                                                                     : "float";
      ASSERT_GT(contact_steps, 100u);
      EXPECT_LT(norm(momentum() - before) / (norm(before) + 1e-12), 1e-12) << name;
      // Rounding accumulates over the 40 000 steps: 7.3e-13 with the double law, 1.4e-12 with the
      // mixed one, 3.6e-10 with the float law, whose levers are float. The bounds sit
      // a few times above each; a lever of the wrong length would break it by orders of magnitude.
      if (rolling == RollingModel::none) {
        const double dl = norm(angular_momentum() - l_before) / norm(l_before);
        std::printf("  angular momentum change, %s law: %.2g\n", name, dl);
        EXPECT_LT(dl, precision == LawPrecision::single ? 1e-9 : 1e-11) << name;
      }
    }
  }
}

TEST(HertzImpact, SphereOnAStifferWallLastsTheWallContactTime) {
  // A soft sphere on a steel wall: the impact lasts the Hertz time of R* = R, m* = m and the
  // E* of both materials, which the time-step advice uses for walls.
  SimulationSettings s;
  s.materials = {test_material(), test_material()};
  s.materials[1].youngs_modulus_pa = 2e11;
  s.materials[1].density_kg_m3 = 7800.0;
  s.models.damping = DampingModel::none;
  s.gravity_m_s2 = {};
  s.walls = {test::floor_plane()};
  s.walls[0].material = 1;
  const double v = 0.5;
  s.particles = {sphere({0, 0, kRadius * 1.0001}, kRadius, {0, 0, -v})};
  const double expected = hertz_wall_contact_time_s(s.materials[0], s.materials[1], kRadius, v);
  s.time_step_s = expected / 2000.0;
  Simulation sim = test::make_simulation(s);
  int steps_in_contact = 0;
  for (int k = 0; k < 100000; ++k) {
    sim.step();
    if (sim.wall_contacts() > 0) {
      ++steps_in_contact;
    } else if (steps_in_contact > 0) {
      break;
    }
  }
  EXPECT_NEAR(steps_in_contact * sim.time_step_s(), expected, 0.01 * expected);
  // Same material on both sides: R* and m* twice the pair's give a time 2^(1/5) longer.
  EXPECT_NEAR(hertz_wall_contact_time_s(s.materials[0], s.materials[0], kRadius, v) /
                  hertz_contact_time_s(s.materials[0], kRadius, v),
              std::pow(2.0, 0.2), 1e-12);
}

}  // namespace
}  // namespace plowshare::dem
