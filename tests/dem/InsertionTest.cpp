#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "DemTestSupport.h"
#include "dem/HcpLatticeSampler.h"
#include "dem/InflowSource.h"
#include "dem/RandomFill.h"

namespace plowshare::dem {
namespace {

TEST(HcpLattice, TouchingSpheresFillAtCloseSphericalPacking) {
  Region box;
  box.min_m = {0, 0, 0};
  box.max_m = {0.05, 0.05, 0.05};
  const double r = 1e-3;
  const auto points = hcp_lattice(box, 2 * r, r);
  double closest = 1e9;
  for (std::size_t i = 0; i < 200; ++i)
    for (std::size_t j = 0; j < points.size(); ++j)
      if (j != i) closest = std::min(closest, norm(points[j] - points[i]));
  EXPECT_NEAR(closest, 2 * r, 1e-12);
  // Interior density of HCP: pi / (3 sqrt 2) = 0.7405.
  const double vol = std::pow(0.05 - 2 * r, 3);
  const double phi = points.size() * 4.0 / 3.0 * std::numbers::pi * r * r * r / vol;
  EXPECT_NEAR(phi, std::numbers::pi / (3 * std::sqrt(2.0)), 0.05);
  for (const auto& p : points) ASSERT_TRUE(box.contains(p, r));
}

TEST(RandomFill, PlacesTheRequestedMassWithoutOverlap) {
  RandomFillSettings f;
  f.region.shape = Region::Shape::cylinder;
  f.region.axis_start_m = {0, 0, 0};
  f.region.axis_direction = {0, 0, 1};
  f.region.radius_m = 0.02;
  f.region.length_m = 0.03;
  f.min_radius_m = 0.8e-3;
  f.max_radius_m = 1.2e-3;
  f.density_kg_m3 = 2500;
  f.target_mass_kg = 0.01;
  auto out = random_fill(f);
  ASSERT_TRUE(out.ok()) << out.error();
  double mass = 0;
  const auto& p = out.value();
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += 4.0 / 3.0 * std::numbers::pi * std::pow(p[i].radius_m, 3) * 2500;
    ASSERT_TRUE(f.region.contains(p[i].position_m, p[i].radius_m));
    for (std::size_t j = 0; j < i; ++j)
      ASSERT_GE(norm(p[i].position_m - p[j].position_m), p[i].radius_m + p[j].radius_m);
  }
  EXPECT_GE(mass, 0.01);
  EXPECT_LT(mass, 0.01 + 4.0 / 3.0 * std::numbers::pi * std::pow(1.2e-3, 3) * 2500);
  f.target_mass_kg = 1.0;  // far more than fits
  const auto too_much = random_fill(f);
  ASSERT_FALSE(too_much.ok());
  EXPECT_NE(too_much.error().find("too small"), std::string::npos);
}

TEST(Inflow, InsertsAtTheMassRate) {
  SimulationSettings s;
  s.materials = {test::test_material()};
  s.walls = {test::box_wall({-0.05, -0.05, 0}, {0.05, 0.05, 0.2}, true)};
  s.expected_min_radius_m = 1e-3;
  s.expected_max_radius_m = 1e-3;
  s.time_step_s = 1e-5;
  Simulation sim = test::make_simulation(s);
  InflowSettings in;
  in.region.min_m = {-0.04, -0.04, 0.15};
  in.region.max_m = {0.04, 0.04, 0.16};
  in.mass_rate_kg_s = 0.05;
  in.min_radius_m = in.max_radius_m = 1e-3;
  in.velocity_m_s = {0, 0, -0.5};
  in.family = 3;
  const InflowSource source = InflowSource::create(in).value();
  for (int k = 0; k < 10000; ++k) {
    sim.step();
    source.apply(sim);
  }
  double mass = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    EXPECT_EQ(sim.particles().family[i], 3u);
    mass += sim.particles().mass[i];
  }
  const double m1 = test::sphere_mass(s.materials[0], 1e-3);
  EXPECT_NEAR(mass, 0.05 * 0.1, 2 * m1);
}

}  // namespace
}  // namespace plowshare::dem
