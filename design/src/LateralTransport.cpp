#include "design/LateralTransport.h"

#include <cmath>
#include <stdexcept>

namespace plowshare::design {

PassDisplacement pass_axial_displacement(const std::vector<double>& start,
                                         const std::vector<double>& end,
                                         const std::vector<std::uint8_t>& engaged) {
  if (start.size() != end.size() || start.size() != engaged.size()) {
    throw std::invalid_argument("pass_axial_displacement: per-particle arrays differ in size");
  }
  PassDisplacement d;
  double sum = 0.0;
  for (std::size_t i = 0; i < start.size(); ++i) {
    if (!engaged[i]) continue;
    sum += std::abs(end[i] - start[i]);
    ++d.engaged_particles;
  }
  d.mean_abs_axial_displacement_m = d.engaged_particles ? sum / d.engaged_particles : 0.0;
  return d;
}

DispersionFit axial_dispersion(const std::vector<AxialSnapshot>& s, double max_lag_s) {
  if (s.size() < 4) throw std::invalid_argument("axial_dispersion: needs at least four snapshots");
  const std::size_t n = s.front().axial_m.size();
  for (const auto& snap : s) {
    if (snap.axial_m.size() != n) throw std::invalid_argument("axial_dispersion: particle counts differ");
  }
  const double dt = s[1].time_s - s[0].time_s;
  if (!(dt > 0.0)) throw std::invalid_argument("axial_dispersion: snapshot times must increase");
  const auto max_lag = static_cast<std::size_t>(std::floor(max_lag_s / dt + 1e-9));
  std::vector<double> lag_s, msd;
  for (std::size_t lag = 1; lag <= max_lag && lag < s.size(); ++lag) {
    // Every time origin contributes: the average over origins and particles.
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t t0 = 0; t0 + lag < s.size(); ++t0) {
      for (std::size_t i = 0; i < n; ++i) {
        const double d = s[t0 + lag].axial_m[i] - s[t0].axial_m[i];
        sum += d * d;
      }
      count += n;
    }
    lag_s.push_back(s[lag].time_s - s[0].time_s);
    msd.push_back(sum / double(count));
  }
  if (lag_s.size() < 3) throw std::invalid_argument("axial_dispersion: fewer than three lags within max_lag_s");
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < lag_s.size(); ++k) {
    mx += lag_s[k];
    my += msd[k];
  }
  mx /= double(lag_s.size());
  my /= double(lag_s.size());
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < lag_s.size(); ++k) {
    sxy += (lag_s[k] - mx) * (msd[k] - my);
    sxx += (lag_s[k] - mx) * (lag_s[k] - mx);
  }
  DispersionFit fit;
  const double slope = sxy / sxx;
  fit.coefficient_m2_s = 0.5 * slope;
  fit.intercept_m2 = my - slope * mx;
  fit.lags = static_cast<int>(lag_s.size());
  return fit;
}

}  // namespace plowshare::design
