// The metric definitions on synthetic load histories whose peaks, bottom values and ratios
// are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../support/SyntheticLoadHistory.h"
#include "design/PlowshareLoadMetrics.h"

using namespace plowshare::design;
using plowshare::test::load_history;
using plowshare::test::rod_angle;

namespace {
constexpr double kPi = std::numbers::pi;

double constant_peak(int) { return 80.0; }
double growing_peak(int turn) { return 60.0 + 10.0 * turn; }
}  // namespace

TEST(PlowshareLoadMetrics, KnownPeakBottomValuesAndRatios) {
  const auto h = load_history(2.0 + 3.2 / 3.0, 2e-5, 10.0, constant_peak, 200.0, -190.0);
  LoadMetricSettings s;
  s.working_area_m2 = 0.01748;
  s.axial_width_m = 0.2534;
  const PlowshareLoadSummary m = summarize_plowshare_loads(h, s);
  // 3.2 turns after the ramp at 3 turns per second of the 180 rpm shaft. The ramp ends with
  // the rod at +x; the first rod-up instant comes 0.75 turn later and starts revolution 0, so
  // two revolutions are complete.
  ASSERT_EQ(m.revolutions.size(), 2u);
  for (const auto& r : m.revolutions) {
    EXPECT_NEAR(r.moment_max_nm, 90.0, 1e-3);
    EXPECT_NEAR(r.moment_at_bottom_nm, 90.0, 1e-3);
    EXPECT_NEAR(r.lateral_force_at_bottom_n, 390.0, 1e-2);  // both wings push outward
    EXPECT_NEAR(r.net_axial_force_at_bottom_n, 10.0, 1e-3);  // what a net force would show
    EXPECT_NEAR(r.force_per_moment_at_bottom_1_m, 390.0 / 90.0, 1e-4);
    EXPECT_NEAR(r.moment_per_area_n_m, 90.0 / 0.01748, 0.1);
    EXPECT_NEAR(r.moment_per_width_n, 90.0 / 0.2534, 1e-2);
    EXPECT_NEAR(r.end_time_s - r.start_time_s, 2.0 * kPi / 18.8496, 1e-4);
  }
  EXPECT_NEAR(m.peak_moment_nm, 90.0, 1e-3);
  EXPECT_NEAR(m.moment_max_nm.standard_deviation, 0.0, 1e-4);
}

TEST(PlowshareLoadMetrics, SpreadOverRevolutionsAndRampExcluded) {
  // Peaks 60 + 10 n in revolution n; during the ramp (turns < 0) the formula gives less than
  // 60, and a huge spike before t = 2 s must not count.
  auto h = load_history(2.0 + 4.8 / 3.0, 2e-5, 0.0, growing_peak, 100.0, -100.0);
  h[1000].moment_nm = 1e6;
  LoadMetricSettings s;
  s.working_area_m2 = 1.0;
  s.axial_width_m = 1.0;
  const PlowshareLoadSummary m = summarize_plowshare_loads(h, s);
  ASSERT_EQ(m.revolutions.size(), 4u);
  const int first_turn = static_cast<int>(std::round((m.revolutions[0].moment_max_nm - 60.0) / 10.0));
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(m.revolutions[k].moment_max_nm, 60.0 + 10.0 * (first_turn + int(k)), 1e-3);
  }
  EXPECT_NEAR(m.moment_max_nm.mean, 60.0 + 10.0 * (first_turn + 1.5), 1e-3);
  EXPECT_NEAR(m.moment_max_nm.standard_deviation, 10.0 * std::sqrt(5.0 / 3.0), 1e-3);
  EXPECT_NEAR(m.peak_moment_nm, 60.0 + 10.0 * (first_turn + 3), 1e-3);
  EXPECT_LT(m.peak_moment_nm, 1e3);
}

TEST(PlowshareLoadMetrics, RatioOfMaximaDiffersFromRatioAtTheSameInstant) {
  // Lateral force peaking a quarter turn after the moment: the two ratios must differ, which
  // is why both are reported.
  std::vector<LoadSample> h;
  for (double t = 0.0; t <= 3.5; t += 2e-5) {
    const double a = rod_angle(t);
    const double m_bump = std::exp(-std::pow(std::remainder(a - 0.5 * kPi, 2 * kPi) / 0.3, 2));
    const double l_bump = std::exp(-std::pow(std::remainder(a - kPi, 2 * kPi) / 0.3, 2));
    h.push_back({t, a, 100.0 * m_bump, 0.0, 200.0 * l_bump, -200.0 * l_bump});
  }
  LoadMetricSettings s;
  s.working_area_m2 = 1.0;
  s.axial_width_m = 1.0;
  const auto m = summarize_plowshare_loads(h, s);
  ASSERT_FALSE(m.revolutions.empty());
  EXPECT_NEAR(m.force_per_moment_of_maxima_1_m.mean, 4.0, 1e-3);
  EXPECT_LT(m.force_per_moment_at_bottom_1_m.mean, 0.01);
}

TEST(PlowshareLoadMetrics, SmoothingLowersANoiseSpike) {
  auto h = load_history(3.5, 1e-4, 10.0, constant_peak, 100.0, -100.0);
  for (std::size_t i = 0; i < h.size(); i += 97) h[i].moment_nm += 50.0;  // sparse spikes
  LoadMetricSettings s;
  s.working_area_m2 = 1.0;
  s.axial_width_m = 1.0;
  const double raw = summarize_plowshare_loads(h, s).peak_moment_nm;
  s.smoothing_window_s = 0.002;
  const double smooth = summarize_plowshare_loads(h, s).peak_moment_nm;
  EXPECT_GT(raw, 130.0);
  // A 2 ms window holds 21 samples and at most one spike: 50 / 21 on top of the bump.
  EXPECT_NEAR(smooth, 90.0 + 50.0 / 21.0, 1.0);
}

TEST(PlowshareLoadMetrics, BadInputIsRefused) {
  LoadMetricSettings s;
  EXPECT_THROW(summarize_plowshare_loads({}, s), std::invalid_argument);
  s.working_area_m2 = 1.0;
  s.axial_width_m = 1.0;
  std::vector<LoadSample> backwards = {{1.0, 0.0}, {0.5, 0.1}};
  EXPECT_THROW(summarize_plowshare_loads(backwards, s), std::invalid_argument);
}
