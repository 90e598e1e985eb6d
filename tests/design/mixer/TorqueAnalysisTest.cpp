// The steady torque's mean, spread and spectrum on signals known in closed form: a torque
// periodic at twice the shaft frequency with a smaller once-a-turn part puts 50 / 54.5 of its
// variance at twice the shaft frequency, and the bins sum to the variance (Parseval).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "design/mixer/TorqueAnalysis.h"

using namespace plowshare::design::mixer;

TEST(TorqueAnalysis, APeriodicTorqueHasItsVarianceAtTwiceTheShaftFrequency) {
  const double shaft_hz = 3.0, dt = 0.001;
  std::vector<double> t, m;
  for (int k = 0; k <= 7000; ++k) {
    const double s = k * dt;
    t.push_back(s);
    m.push_back(90.0 + 10.0 * std::sin(2.0 * std::numbers::pi * 2.0 * shaft_hz * s) +
                3.0 * std::sin(2.0 * std::numbers::pi * shaft_hz * s + 0.3) + (s < 2.0 ? 50.0 : 0.0));
  }
  // The steady window: the 5000 samples from 2 s, 15 whole turns (the ramp's offset left
  // out); its ends half a step off the samples, so that rounding decides none of them.
  const TorqueAnalysis a = analyze_torque(t, m, 2.0 - 0.5 * dt, 7.0 - 0.5 * dt, shaft_hz);
  EXPECT_EQ(a.samples, 5000u);
  EXPECT_NEAR(a.mean_nm, 90.0, 1e-9);
  const double variance = 50.0 + 4.5;  // amplitude^2 / 2 each
  EXPECT_NEAR(a.standard_deviation_nm, std::sqrt(variance * 5000.0 / 4999.0), 1e-6);
  double sum = 0.0;
  for (double v : a.variance_nm2) sum += v;
  EXPECT_NEAR(sum, variance, 1e-6);
  EXPECT_NEAR(a.peak_frequency_hz, 2.0 * shaft_hz, 1e-9);
  EXPECT_NEAR(a.share_at_twice_shaft_frequency, 50.0 / variance, 1e-9);
}

TEST(TorqueAnalysis, UnevenSamplesAShortWindowAndNonFiniteTorquesAreRefused) {
  std::vector<double> t = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, m(10, 1.0);
  EXPECT_NO_THROW(analyze_torque(t, m, 0.0, 9.0, 0.1));
  EXPECT_THROW(analyze_torque(t, m, 0.0, 5.0, 0.1), std::invalid_argument);  // 6 samples
  t[4] = 4.5;
  EXPECT_THROW(analyze_torque(t, m, 0.0, 9.0, 0.1), std::invalid_argument);
  t[4] = 4.0;
  m[3] = NAN;
  EXPECT_THROW(analyze_torque(t, m, 0.0, 9.0, 0.1), std::invalid_argument);
}
