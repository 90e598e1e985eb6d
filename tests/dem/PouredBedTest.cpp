#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "DemTestSupport.h"
#include "dem/RandomFill.h"

namespace plowshare::dem {
namespace {

using test::test_material;

constexpr double kR = 1e-3;

std::vector<ParticleSpec> loose_fill(Vec3 lo, Vec3 hi, std::size_t n, std::uint64_t seed) {
  RandomFillSettings f;
  f.region.min_m = lo;
  f.region.max_m = hi;
  f.min_radius_m = kR;
  f.max_radius_m = kR;
  f.target_count = n;
  f.seed = seed;
  auto out = random_fill(f);
  EXPECT_TRUE(out.ok()) << out.error();
  return out.value();
}

SimulationSettings bed_settings(double mu, double crr) {
  SimulationSettings s;
  s.materials = {test_material(0.5, mu, crr, 5e6)};
  s.time_step_s = 1e-5;
  s.threads = 2;
  return s;
}

// Fraction of a grid of sample points inside spheres, in the box [lo, hi].
double solid_fraction(const ParticleStore& p, Vec3 lo, Vec3 hi) {
  const int n = 30;
  std::size_t inside = 0, total = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 x{lo.x + (i + 0.5) / n * (hi.x - lo.x), lo.y + (j + 0.5) / n * (hi.y - lo.y),
                     lo.z + (k + 0.5) / n * (hi.z - lo.z)};
        ++total;
        for (std::size_t q = 0; q < p.size(); ++q)
          if (norm2(p.position[q] - x) < p.radius[q] * p.radius[q]) {
            ++inside;
            break;
          }
      }
  return double(inside) / double(total);
}

TEST(PouredBedSlowThreaded, SolidFractionIsInTheRandomPackingRange) {
  SimulationSettings s = bed_settings(0.3, 0.0);
  const double w = 24 * kR;
  s.walls = {test::box_wall({0, 0, 0}, {w, w, 0.2}, true)};
  s.particles = loose_fill({0, 0, 0}, {w, w, 0.06}, 2200, 3);
  Simulation sim = test::make_simulation(s);
  sim.run_steps(25000);
  double top = 0.0;
  for (const auto& x : sim.particles().position) top = std::max(top, x.z);
  const double m = 4 * kR;  // stay clear of the walls and the free surface
  ASSERT_GT(top - 3 * m, 2 * m);
  const double phi = solid_fraction(sim.particles(), {m, m, m}, {w - m, w - m, top - 2 * m});
  std::printf("poured bed solid fraction %.4f\n", phi);
  EXPECT_GE(phi, 0.56);
  EXPECT_LE(phi, 0.64);
}

// Column collapse in a slot: settle behind a gate, remove it, measure the slope of the heap.
double repose_angle_deg(double mu, double crr, LawPrecision precision = LawPrecision::double_precision,
                        std::uint64_t seed = 9) {
  SimulationSettings s = bed_settings(mu, crr);
  s.models.precision = precision;
  const double depth = 8 * kR, width = 16 * kR, length = 70 * kR;
  WallSettings slot = test::box_wall({0, 0, 0}, {length, depth, 1.0}, true);
  WallSettings gate;
  gate.name = "gate";
  gate.point_m = {width, 0, 0};
  gate.normal = {-1, 0, 0};
  s.walls = {slot, gate};
  s.particles = loose_fill({0, 0, 0}, {width, depth, 0.12}, 1000, seed);
  Simulation sim = test::make_simulation(s);
  sim.run_steps(14000);
  sim.set_wall_enabled(1, false);
  sim.run_steps(26000);
  // Height profile in bins of one diameter along x.
  const int bins = int(length / (2 * kR));
  std::vector<double> h(bins, 0.0);
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int b = std::clamp(int(p.position[i].x / (2 * kR)), 0, bins - 1);
    h[b] = std::max(h[b], p.position[i].z + p.radius[i]);
  }
  const double h_max = *std::max_element(h.begin(), h.end());
  // Least-squares slope over the bins between 20% and 80% of the height.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int b = 0; b < bins; ++b) {
    if (h[b] < 0.2 * h_max || h[b] > 0.8 * h_max) continue;
    const double x = (b + 0.5) * 2 * kR;
    sx += x;
    sy += h[b];
    sxx += x * x;
    sxy += x * h[b];
    ++n;
  }
  EXPECT_GE(n, 3);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return std::atan(-slope) * 180.0 / std::numbers::pi;
}

TEST(PouredBedSlowThreaded, ReposeAngleGrowsWithFrictionAndRollingResistance) {
  const double low = repose_angle_deg(0.3, 0.0);
  const double high = repose_angle_deg(0.6, 0.3);
  std::printf("repose angle: mu 0.3 / Crr 0 -> %.1f deg, mu 0.6 / Crr 0.3 -> %.1f deg\n", low, high);
  EXPECT_GT(low, 1.0);
  EXPECT_LT(high, 60.0);
  EXPECT_GT(high, low + 8.0);
}

// The law in float (SinglePrecisionBatchLaw.h) stands the same heap. Runs in the two precisions
// part as chaotic flows do, so a heap's angle agrees only to its scatter between fills (eight
// fills: 42.5 +- 1.4 deg in double, 42.6 +- 1.9 in float, 41.7 +- 1.1 in mixed);
// the means of three fills are compared, their difference's spread about 1.3 deg. A float law
// that rounded the tangential history between steps stood heaps 1.1 to 3.1 deg lower on each
// of four fills; halving friction and dropping rolling resistance takes them 30 deg lower.
TEST(PouredBedSlowThreaded, ReposeAngleInFloatIsThatOfDouble) {
  double in_double = 0.0, in_float = 0.0;
  for (std::uint64_t seed : {9, 10, 11}) {
    in_double += repose_angle_deg(0.6, 0.3, LawPrecision::double_precision, seed) / 3.0;
    in_float += repose_angle_deg(0.6, 0.3, LawPrecision::single, seed) / 3.0;
  }
  std::printf("repose angle, mu 0.6 / Crr 0.3, mean of three fills: double %.1f deg, float %.1f deg\n", in_double,
              in_float);
  EXPECT_NEAR(in_float, in_double, 3.0);
}

}  // namespace
}  // namespace plowshare::dem

#include "dem/ClumpInsertion.h"

namespace plowshare::dem {
namespace {

// The paper's corn starch grain poured into a box packs far more loosely than spheres of the
// same volume (the paper: 34 % for uncompressed corn starch). Same material (friction 0.85,
// rolling resistance 0.2, restitution 0.3), same number of bodies, same pour.
double poured_solid_fraction(bool clumps, std::size_t count) {
  const ClumpTemplate grain = corn_starch_clump(4e-3).value();
  const double r_eq = std::cbrt(3.0 * grain.volume_m3 / (4.0 * std::numbers::pi));
  SimulationSettings s;
  Material starch = test_material(0.3, 0.85, 0.2, 2e6);
  starch.density_kg_m3 = 1450.0;
  s.materials = {starch};
  s.time_step_s = 1e-5;
  s.threads = 2;
  const double w = 0.024;
  s.walls = {test::box_wall({0, 0, 0}, {w, w, 0.3}, true)};
  RandomFillSettings f;
  f.region.min_m = {0, 0, 0};
  f.region.max_m = {w, w, 0.12};
  f.target_count = count;
  f.seed = 21;
  if (clumps) {
    s.clump_templates = {grain};
    s.clumps = random_clump_fill(f, grain, ClumpSpec{}).value();
  } else {
    f.min_radius_m = f.max_radius_m = r_eq;
    s.particles = random_fill(f).value();
  }
  Simulation sim = test::make_simulation(s);
  sim.run_steps(30000);
  double top = 0.0;
  for (const auto& x : sim.particles().position) top = std::max(top, x.z);
  const double m = 2.0 * grain.bounding_radius_m;  // clear of walls and the free surface
  EXPECT_GT(top - 2 * m, 2 * m);
  // Settled: the mean speed is far below the 1.5 m/s of the fall.
  const EnergyReport e = sim.energies();
  const double mass = double(count) * grain.mass_kg(starch.density_kg_m3);
  EXPECT_LT(std::sqrt(2.0 * e.translational_j / mass), 0.02);
  // Union volume: a sample point counts once however many member spheres cover it.
  return solid_fraction(sim.particles(), {m, m, m}, {w - m, w - m, top - 1.5 * m});
}

TEST(PouredBedSlowThreaded, CornStarchGrainsPackMoreLooselyThanEqualVolumeSpheres) {
  const double spheres = poured_solid_fraction(false, 500);
  const double grains = poured_solid_fraction(true, 500);
  std::printf("poured solid fraction: spheres %.4f, corn starch grains %.4f\n", spheres, grains);
  EXPECT_LT(grains, spheres - 0.05);
  EXPECT_GT(grains, 0.2);
}

}  // namespace
}  // namespace plowshare::dem
