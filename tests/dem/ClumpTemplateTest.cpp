// Mass properties of sphere unions against closed forms, and the paper's corn starch grain.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/ClumpTemplate.h"

using namespace plowshare::dem;

namespace {
constexpr double kPi = std::numbers::pi;
// Axial moment of inertia per unit density of a spherical cap of height h of a sphere R.
double cap_axial_moment(double R, double h) {
  return kPi * h * h * h * (20 * R * R - 15 * R * h + 3 * h * h) / 30.0;
}
}  // namespace

TEST(ClumpTemplate, SingleSphereIsASphere) {
  const double R = 0.002;
  auto t = make_clump_template("one", {{{0.01, -0.02, 0.003}, R}});
  ASSERT_TRUE(t) << t.error();
  const double V = 4.0 / 3.0 * kPi * R * R * R;
  EXPECT_NEAR(t->volume_m3 / V, 1.0, 2e-4);
  for (double I : {t->principal_moments_m5.x, t->principal_moments_m5.y, t->principal_moments_m5.z}) {
    EXPECT_NEAR(I / (0.4 * V * R * R), 1.0, 5e-4);
  }
  EXPECT_NEAR(norm(t->members[0].centre_m), 0.0, 1e-6 * R);  // centred on its mass
  EXPECT_NEAR(t->bounding_radius_m / R, 1.0, 1e-6);
}

TEST(ClumpTemplate, TwoOverlappingSpheresMatchTheAnalyticUnion) {
  const double R = 1.0, d = 1.0;  // centres one radius apart: a large lens is shared
  auto t = make_clump_template("pair", {{{-0.5 * d, 0.3, 0.2}, R}, {{0.5 * d, 0.3, 0.2}, R}}, 240);
  ASSERT_TRUE(t) << t.error();
  const double sphere = 4.0 / 3.0 * kPi * R * R * R;
  const double lens = kPi * (4 * R + d) * (2 * R - d) * (2 * R - d) / 12.0;
  EXPECT_NEAR(t->volume_m3 / (2 * sphere - lens), 1.0, 5e-4);
  // Counting the overlap twice would be 2 sphere: far outside the tolerance.
  EXPECT_GT(std::abs(t->volume_m3 / (2 * sphere) - 1.0), 0.1);
  const double h = R - 0.5 * d;
  const double axial = 2 * 0.4 * sphere * R * R - 2 * cap_axial_moment(R, h);
  // Principal moments ascend: the smallest is about the line of centres.
  EXPECT_NEAR(t->principal_moments_m5.x / axial, 1.0, 1e-3);
  EXPECT_NEAR(t->principal_moments_m5.y / t->principal_moments_m5.z, 1.0, 1e-3);
  EXPECT_NEAR(std::abs(t->members[0].centre_m.x), 0.5 * d, 1e-3);
  EXPECT_NEAR(t->members[0].centre_m.y, 0.0, 1e-3);
  EXPECT_NEAR(t->input_centre_of_mass_m.y, 0.3, 1e-9);
}

TEST(ClumpTemplate, CornStarchGrainAsInFigureSix) {
  auto t = corn_starch_clump(1.7e-3);
  ASSERT_TRUE(t) << t.error();
  ASSERT_EQ(t->members.size(), 11u);
  double extent = 0.0;
  for (const auto& a : t->members)
    for (const auto& b : t->members) extent = std::max(extent, norm(a.centre_m - b.centre_m) + a.radius_m + b.radius_m);
  EXPECT_NEAR(extent, 1.7e-3, 1e-9);
  const double central = t->members[0].radius_m;
  double sum = 4.0 / 3.0 * kPi * std::pow(central, 3);
  for (std::size_t k = 1; k < 11; ++k) {
    EXPECT_NEAR(t->members[k].radius_m / central, 3.0 / 8.0, 1e-12);
    EXPECT_NEAR(norm(t->members[k].centre_m - t->members[0].centre_m) / central, 1.3, 1e-6);
    sum += 4.0 / 3.0 * kPi * std::pow(t->members[k].radius_m, 3);
  }
  // Overlaps with the central sphere are counted once.
  EXPECT_LT(t->volume_m3, 0.995 * sum);
  EXPECT_GT(t->volume_m3, 4.0 / 3.0 * kPi * std::pow(central, 3));
  // Ten points spread evenly: the grain is nearly isotropic.
  EXPECT_NEAR(t->principal_moments_m5.x / t->principal_moments_m5.z, 1.0, 0.1);
  // Scaled to the mixers' 2 mm radius, everything scales with it.
  auto big = corn_starch_clump(4e-3);
  ASSERT_TRUE(big);
  EXPECT_NEAR(big->volume_m3 / t->volume_m3, std::pow(4.0 / 1.7, 3), 2e-3 * std::pow(4.0 / 1.7, 3));
  EXPECT_NEAR(big->bounding_radius_m, 2e-3, 1e-3 * 2e-3);
}

TEST(ClumpTemplate, BadInputIsRefused) {
  EXPECT_FALSE(make_clump_template("none", {}));
  EXPECT_FALSE(make_clump_template("neg", {{{0, 0, 0}, -1.0}}));
  EXPECT_FALSE(corn_starch_clump(0.0));
}
