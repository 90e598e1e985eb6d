#pragma once
// The shaft torque of a mixer run over its steady window: mean and spread, and where its
// variance lies in frequency. Two plowshares 180 degrees apart load the shaft twice a turn, so
// the paper's torque is periodic at twice the shaft frequency; the analysis says how much of the
// variance sits there.
#include <vector>

namespace plowshare::design::mixer {

struct TorqueAnalysis {
  double mean_nm = 0.0;
  double standard_deviation_nm = 0.0;  // over the window's samples
  std::size_t samples = 0;
  // One-sided power spectrum of the window (mean removed): bin k at k / window length.
  std::vector<double> frequency_hz;
  std::vector<double> variance_nm2;  // each bin's share of the variance; they sum to it
  double peak_frequency_hz = 0.0;    // the bin holding the most variance
  // The share of the variance within half a shaft frequency of twice the shaft frequency.
  double share_at_twice_shaft_frequency = 0.0;
};

// `time_s` evenly spaced (within 1e-6 of the mean step) and increasing, one torque a time;
// the window [from_s, to_s] holds at least 8 samples. Throws std::invalid_argument otherwise.
TorqueAnalysis analyze_torque(const std::vector<double>& time_s, const std::vector<double>& torque_nm, double from_s,
                              double to_s, double shaft_frequency_hz);

}  // namespace plowshare::design::mixer
