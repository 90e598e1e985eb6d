#include "design/PlowshareLoadMetrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace plowshare::design {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::vector<LoadSample> smoothed(const std::vector<LoadSample>& h, double window) {
  if (window <= 0.0 || h.size() < 3) return h;
  std::vector<LoadSample> out = h;
  std::size_t lo = 0, hi = 0;
  double m = 0, n = 0, l = 0, r = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    while (hi < h.size() && h[hi].time_s <= h[i].time_s + 0.5 * window) {
      m += h[hi].moment_nm;
      n += h[hi].net_axial_force_n;
      l += h[hi].left_wing_axial_force_n;
      r += h[hi].right_wing_axial_force_n;
      ++hi;
    }
    while (h[lo].time_s < h[i].time_s - 0.5 * window) {
      m -= h[lo].moment_nm;
      n -= h[lo].net_axial_force_n;
      l -= h[lo].left_wing_axial_force_n;
      r -= h[lo].right_wing_axial_force_n;
      ++lo;
    }
    const double count = static_cast<double>(hi - lo);
    out[i].moment_nm = m / count;
    out[i].net_axial_force_n = n / count;
    out[i].left_wing_axial_force_n = l / count;
    out[i].right_wing_axial_force_n = r / count;
  }
  return out;
}

MetricSpread spread(const std::vector<RevolutionMetrics>& revs,
                    double RevolutionMetrics::*field) {
  MetricSpread s;
  s.count = static_cast<int>(revs.size());
  if (revs.empty()) return s;
  s.min = s.max = revs.front().*field;
  double sum = 0.0;
  for (const auto& r : revs) {
    sum += r.*field;
    s.min = std::min(s.min, r.*field);
    s.max = std::max(s.max, r.*field);
  }
  s.mean = sum / s.count;
  if (s.count > 1) {
    double sq = 0.0;
    for (const auto& r : revs) sq += (r.*field - s.mean) * (r.*field - s.mean);
    s.standard_deviation = std::sqrt(sq / (s.count - 1));
  }
  return s;
}

double ratio(double a, double b) { return b != 0.0 ? a / b : 0.0; }

}  // namespace

double lateral_force_n(const LoadSample& s) {
  return s.left_wing_axial_force_n - s.right_wing_axial_force_n;
}

PlowshareLoadSummary summarize_plowshare_loads(const std::vector<LoadSample>& raw,
                                               const LoadMetricSettings& settings) {
  if (settings.working_area_m2 <= 0.0 || settings.axial_width_m <= 0.0) {
    throw std::invalid_argument("plowshare metrics need a positive working area and axial width");
  }
  for (std::size_t i = 1; i < raw.size(); ++i) {
    if (!(raw[i].time_s > raw[i - 1].time_s) || !(raw[i].rod_angle_rad >= raw[i - 1].rod_angle_rad)) {
      throw std::invalid_argument("load history must have increasing time and non-decreasing angle");
    }
  }
  const std::vector<LoadSample> h = smoothed(raw, settings.smoothing_window_s);
  PlowshareLoadSummary summary;
  // First sample after the ramp; the first revolution starts at the next rod-up instant.
  std::size_t i = 0;
  while (i < h.size() && h[i].time_s < settings.ramp_end_time_s) ++i;
  if (i >= h.size()) return summary;
  double next_top = std::ceil(turns_since_rod_up(h[i].rod_angle_rad));
  int index = 0;
  while (true) {
    // Samples of revolution [next_top, next_top + 1) in turns since a rod-up instant.
    std::size_t first = i;
    while (first < h.size() && turns_since_rod_up(h[first].rod_angle_rad) < next_top) ++first;
    std::size_t end = first;
    while (end < h.size() && turns_since_rod_up(h[end].rod_angle_rad) < next_top + 1.0) ++end;
    if (end >= h.size() || first >= end) break;  // incomplete revolution at the end
    if (settings.max_revolutions > 0 && index >= settings.max_revolutions) break;
    RevolutionMetrics r;
    r.index = index++;
    r.start_time_s = h[first].time_s;
    r.end_time_s = h[end].time_s;
    r.moment_max_nm = -1e300;
    r.lateral_force_max_n = -1e300;
    for (std::size_t k = first; k < end; ++k) {
      r.moment_max_nm = std::max(r.moment_max_nm, h[k].moment_nm);
      r.lateral_force_max_n = std::max(r.lateral_force_max_n, lateral_force_n(h[k]));
    }
    // The bottom instant lies half a turn after the rod-up instant.
    const double bottom_angle = kRodUpAngle_rad + kTwoPi * next_top + std::numbers::pi;
    std::size_t k = first;
    while (k + 1 < end && h[k + 1].rod_angle_rad < bottom_angle) ++k;
    const auto& a = h[k];
    const auto& b = h[std::min(k + 1, end)];
    const double span = b.rod_angle_rad - a.rod_angle_rad;
    const double w = span > 0.0 ? std::clamp((bottom_angle - a.rod_angle_rad) / span, 0.0, 1.0) : 0.0;
    auto lerp = [&](double x, double y) { return x + w * (y - x); };
    r.moment_at_bottom_nm = lerp(a.moment_nm, b.moment_nm);
    r.lateral_force_at_bottom_n = lerp(lateral_force_n(a), lateral_force_n(b));
    r.net_axial_force_at_bottom_n = lerp(a.net_axial_force_n, b.net_axial_force_n);
    r.force_per_moment_at_bottom_1_m = ratio(r.lateral_force_at_bottom_n, r.moment_at_bottom_nm);
    r.force_per_moment_of_maxima_1_m = ratio(r.lateral_force_max_n, r.moment_max_nm);
    r.moment_per_area_n_m = r.moment_max_nm / settings.working_area_m2;
    r.moment_per_width_n = r.moment_max_nm / settings.axial_width_m;
    summary.revolutions.push_back(r);
    summary.peak_moment_nm = std::max(summary.peak_moment_nm, r.moment_max_nm);
    summary.peak_lateral_force_n = std::max(summary.peak_lateral_force_n, r.lateral_force_max_n);
    i = first;
    next_top += 1.0;
  }
  const auto& revs = summary.revolutions;
  summary.moment_max_nm = spread(revs, &RevolutionMetrics::moment_max_nm);
  summary.lateral_force_max_n = spread(revs, &RevolutionMetrics::lateral_force_max_n);
  summary.moment_at_bottom_nm = spread(revs, &RevolutionMetrics::moment_at_bottom_nm);
  summary.lateral_force_at_bottom_n = spread(revs, &RevolutionMetrics::lateral_force_at_bottom_n);
  summary.net_axial_force_at_bottom_n = spread(revs, &RevolutionMetrics::net_axial_force_at_bottom_n);
  summary.force_per_moment_at_bottom_1_m =
      spread(revs, &RevolutionMetrics::force_per_moment_at_bottom_1_m);
  summary.force_per_moment_of_maxima_1_m =
      spread(revs, &RevolutionMetrics::force_per_moment_of_maxima_1_m);
  summary.moment_per_area_n_m = spread(revs, &RevolutionMetrics::moment_per_area_n_m);
  summary.moment_per_width_n = spread(revs, &RevolutionMetrics::moment_per_width_n);
  return summary;
}

}  // namespace plowshare::design
