// A history cut into revolutions over shaft angle, and their mean, on a signal whose answer
// is known: two revolutions of the same cosine offset by +d and -d average to the cosine.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "design/report/RevolutionCurves.h"

using namespace plowshare::design::report;

namespace {

constexpr double kOmega = 18.8496;  // rad/s: 180 rpm
const double kPeriod = 2.0 * std::numbers::pi / kOmega;

}  // namespace

TEST(ReportRevolutionCurves, RevolutionsLieOverTheAngleAndTheirMeanIsTheCommonShape) {
  std::vector<double> t, angle, value;
  const double t0 = 0.1, dt = 0.0005;
  for (double s = 0.0; s <= t0 + 2.5 * kPeriod; s += dt) {
    t.push_back(s);
    angle.push_back(kOmega * s);
    const double phase = kOmega * (s - t0);
    const double offset = s < t0 + kPeriod ? 7.0 : -7.0;
    value.push_back(100.0 + 40.0 * std::cos(phase) + offset);
  }
  // The third window runs past the history's end: left out.
  const std::vector<RevolutionWindow> windows = {
      {t0, t0 + kPeriod}, {t0 + kPeriod, t0 + 2.0 * kPeriod}, {t0 + 2.0 * kPeriod, t0 + 3.0 * kPeriod}};
  const RevolutionCurves c = revolution_curves(t, angle, value, windows, 72);
  ASSERT_EQ(c.revolutions.size(), 2u);
  for (const auto& r : c.revolutions) {
    EXPECT_DOUBLE_EQ(r.angle_deg.front(), 0.0);
    EXPECT_NEAR(r.angle_deg.back(), 360.0, 1e-6);
    for (std::size_t k = 1; k < r.angle_deg.size(); ++k) EXPECT_GE(r.angle_deg[k], r.angle_deg[k - 1]);
  }
  // The first revolution at 180 deg: 100 - 40 + 7.
  const auto& first = c.revolutions[0];
  std::size_t mid = 0;
  while (first.angle_deg[mid] < 180.0) ++mid;
  EXPECT_NEAR(first.value[mid], 67.0, 0.1);
  ASSERT_EQ(c.mean.angle_deg.size(), 72u);
  for (std::size_t b = 0; b < c.mean.angle_deg.size(); ++b) {
    const double expected = 100.0 + 40.0 * std::cos(c.mean.angle_deg[b] * std::numbers::pi / 180.0);
    EXPECT_NEAR(c.mean.value[b], expected, 0.05) << c.mean.angle_deg[b];
  }
}

TEST(ReportRevolutionCurves, NoWindowNoCurveAndMismatchedListsAreRefused) {
  const std::vector<double> t = {0.0, 1.0}, a = {0.0, 1.0}, v = {1.0, 2.0};
  EXPECT_TRUE(revolution_curves(t, a, v, {}).revolutions.empty());
  EXPECT_THROW(revolution_curves(t, a, {1.0}, {{0.0, 1.0}}), std::invalid_argument);
}
