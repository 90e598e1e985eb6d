#pragma once
// A direct measure of the sideways transport that the paper shows only in pictures, from
// particle trajectories (docs/metrics.md):
// - per pass (rod-up to rod-up), the mean absolute axial displacement of the particles the
//   plowshare touched during that pass;
// - the axial dispersion coefficient D from the growth of the mean square axial displacement,
//   MSD(lag) = 2 D lag + c, fitted by least squares over lags up to max_lag_s (the drum's end
//   walls bound the MSD, so only lags short against the time to cross the drum count).
#include <cstdint>
#include <vector>

namespace plowshare::design {

struct AxialSnapshot {
  double time_s = 0.0;
  std::vector<double> axial_m;  // per particle, same order in every snapshot
};

struct PassDisplacement {
  int engaged_particles = 0;
  double mean_abs_axial_displacement_m = 0.0;
};

// start/end: axial positions at the pass's rod-up instants; engaged[i] != 0 when particle i
// touched the plowshare during the pass. Throws std::invalid_argument on size mismatch.
PassDisplacement pass_axial_displacement(const std::vector<double>& start_axial_m,
                                         const std::vector<double>& end_axial_m,
                                         const std::vector<std::uint8_t>& engaged);

struct DispersionFit {
  double coefficient_m2_s = 0.0;
  double intercept_m2 = 0.0;
  int lags = 0;
};

// Snapshots equally spaced in time. Throws std::invalid_argument with fewer than three
// usable lags or mismatched particle counts.
DispersionFit axial_dispersion(const std::vector<AxialSnapshot>& snapshots, double max_lag_s);

}  // namespace plowshare::design
