#include "design/report/RevolutionCurves.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace plowshare::design::report {
namespace {

// Linear interpolation of ys over increasing xs at x (xs covers x).
double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  const auto hi = std::lower_bound(xs.begin(), xs.end(), x);
  if (hi == xs.begin()) return ys.front();
  if (hi == xs.end()) return ys.back();
  const std::size_t k = std::size_t(hi - xs.begin());
  const double span = xs[k] - xs[k - 1];
  const double f = span > 0.0 ? (x - xs[k - 1]) / span : 0.0;
  return ys[k - 1] + f * (ys[k] - ys[k - 1]);
}

}  // namespace

RevolutionCurves revolution_curves(const std::vector<double>& time_s, const std::vector<double>& angle,
                                   const std::vector<double>& value, const std::vector<RevolutionWindow>& windows,
                                   int bins) {
  if (time_s.size() != angle.size() || time_s.size() != value.size())
    throw std::invalid_argument("revolution curves: time, angle and value lists differ in length");
  RevolutionCurves out;
  if (time_s.size() < 2 || bins < 1) return out;
  const double to_deg = 180.0 / std::numbers::pi;
  for (const auto& w : windows) {
    if (!(w.start_time_s >= time_s.front() && w.end_time_s <= time_s.back() && w.end_time_s > w.start_time_s)) continue;
    const double start_angle = interpolate(time_s, angle, w.start_time_s);
    RevolutionCurves::Curve c;
    c.angle_deg.push_back(0.0);
    c.value.push_back(interpolate(time_s, value, w.start_time_s));
    for (std::size_t k = 0; k < time_s.size(); ++k) {
      if (time_s[k] <= w.start_time_s || time_s[k] >= w.end_time_s) continue;
      c.angle_deg.push_back(std::clamp((angle[k] - start_angle) * to_deg, 0.0, 360.0));
      c.value.push_back(value[k]);
    }
    c.angle_deg.push_back(std::max(c.angle_deg.back(), (interpolate(time_s, angle, w.end_time_s) - start_angle) * to_deg));
    c.value.push_back(interpolate(time_s, value, w.end_time_s));
    out.revolutions.push_back(std::move(c));
  }
  if (out.revolutions.empty()) return out;
  for (int b = 0; b < bins; ++b) {
    const double at = (b + 0.5) * 360.0 / bins;
    double sum = 0.0;
    for (const auto& c : out.revolutions) sum += interpolate(c.angle_deg, c.value, at);
    out.mean.angle_deg.push_back(at);
    out.mean.value.push_back(sum / double(out.revolutions.size()));
  }
  return out;
}

}  // namespace plowshare::design::report
