#include "design/mixer/TorqueAnalysis.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace plowshare::design::mixer {

TorqueAnalysis analyze_torque(const std::vector<double>& time_s, const std::vector<double>& torque_nm, double from_s,
                              double to_s, double shaft_frequency_hz) {
  if (time_s.size() != torque_nm.size()) throw std::invalid_argument("torque analysis: times and torques differ in count");
  if (!(shaft_frequency_hz > 0.0)) throw std::invalid_argument("torque analysis: the shaft frequency must be > 0 Hz");
  std::vector<double> x;
  double first = 0.0, last = 0.0;
  for (std::size_t k = 0; k < time_s.size(); ++k) {
    if (time_s[k] < from_s || time_s[k] > to_s) continue;
    if (!std::isfinite(torque_nm[k])) throw std::invalid_argument("torque analysis: a torque in the window is not finite");
    if (x.empty()) first = time_s[k];
    last = time_s[k];
    x.push_back(torque_nm[k]);
  }
  const std::size_t n = x.size();
  if (n < 8) throw std::invalid_argument("torque analysis: the window holds " + std::to_string(n) + " samples, at least 8 needed");
  const double dt = (last - first) / double(n - 1);
  for (std::size_t k = 0, j = 0; k < time_s.size(); ++k) {
    if (time_s[k] < from_s || time_s[k] > to_s) continue;
    if (std::fabs(time_s[k] - (first + double(j) * dt)) > 1e-6 * dt)
      throw std::invalid_argument("torque analysis: the samples are not evenly spaced in time");
    ++j;
  }
  TorqueAnalysis a;
  a.samples = n;
  for (double v : x) a.mean_nm += v;
  a.mean_nm /= double(n);
  double variance = 0.0;
  for (double& v : x) v -= a.mean_nm, variance += v * v;
  variance /= double(n);
  a.standard_deviation_nm = std::sqrt(variance * double(n) / double(n - 1));
  // Parseval: the variance is the sum over k of |X_k|^2 / n^2, folded onto k <= n/2.
  const double window_s = dt * double(n);
  double best = -1.0, near_twice = 0.0;
  for (std::size_t k = 1; k <= n / 2; ++k) {
    double re = 0.0, im = 0.0;
    const double w = 2.0 * std::numbers::pi * double(k) / double(n);
    for (std::size_t j = 0; j < n; ++j) re += x[j] * std::cos(w * double(j)), im -= x[j] * std::sin(w * double(j));
    const double folded = (2 * k == n ? 1.0 : 2.0) * (re * re + im * im) / (double(n) * double(n));
    const double f = double(k) / window_s;
    a.frequency_hz.push_back(f);
    a.variance_nm2.push_back(folded);
    if (folded > best) best = folded, a.peak_frequency_hz = f;
    if (std::fabs(f - 2.0 * shaft_frequency_hz) <= 0.5 * shaft_frequency_hz) near_twice += folded;
  }
  a.share_at_twice_shaft_frequency = variance > 0.0 ? near_twice / variance : 0.0;
  return a;
}

}  // namespace plowshare::design::mixer
