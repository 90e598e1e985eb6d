#pragma once
// Synthetic load histories of one plowshare whose peaks, bottom values and ratios are known in
// closed form, for the tests of the metric definitions and of what is reported from them.
#include <cmath>
#include <numbers>
#include <vector>

#include "design/PlowshareLoadMetrics.h"

namespace plowshare::test {

// The paper's shaft: 9.4248 rad/s2 for 2 s, then 18.8496 rad/s. The rod starts at angle 0.
inline double rod_angle(double t) {
  const double alpha = 9.4248, ramp = 2.0;
  return t < ramp ? 0.5 * alpha * t * t : 0.5 * alpha * ramp * ramp + alpha * ramp * (t - ramp);
}

// Revolution n after the ramp spans [n, n + 1) in this count, from a rod-up instant (angle
// 3 pi / 2) to the next.
inline int turn_of(double rod_angle_rad) {
  constexpr double kPi = std::numbers::pi;
  return static_cast<int>(std::floor((rod_angle_rad - 1.5 * kPi) / (2.0 * kPi)));
}

// Area and width of 1: the per-area and per-width metrics equal the moment.
inline design::LoadMetricSettings unit_blade_settings() {
  design::LoadMetricSettings s;
  s.working_area_m2 = 1.0;
  s.axial_width_m = 1.0;
  return s;
}

// A bump centred on the bottom position (rod down, angle pi/2 + 2 pi n) with a given height
// for revolution n (counted from the first rod-up instant after the ramp).
inline std::vector<design::LoadSample> load_history(double duration_s, double dt, double moment_base,
                                                    double (*peak_of_turn)(int), double left,
                                                    double right) {
  constexpr double kPi = std::numbers::pi;
  std::vector<design::LoadSample> h;
  for (double t = 0.0; t <= duration_s; t += dt) {
    const double a = rod_angle(t);
    const double from_bottom = std::remainder(a - 0.5 * kPi, 2.0 * kPi);
    const int turn = turn_of(a);
    const double bump = std::exp(-from_bottom * from_bottom / (0.3 * 0.3));
    const double peak = peak_of_turn(turn);
    h.push_back({t, a, moment_base + peak * bump, 10.0 * bump, left * bump, right * bump});
  }
  return h;
}

}  // namespace plowshare::test
