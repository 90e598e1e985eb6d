#pragma once

#include <vector>

#include "dem/Observer.h"
#include "dem/WallLoad.h"

namespace plowshare::dem {

// One sample of a run's observables.
struct TimeSeriesSample {
  double time_s = 0.0;
  double kinetic_energy_j = 0.0;
  double rotational_energy_j = 0.0;
  std::size_t particles = 0;
  std::size_t particle_contacts = 0;
  std::size_t wall_contacts = 0;
  std::vector<WallLoad> walls;
};

// Keeps the samples in memory, for callers that compute metrics without reading a file.
class TimeSeriesRecorder : public Observer {
 public:
  void on_sample(const Simulation& sim) override;
  const std::vector<TimeSeriesSample>& samples() const { return samples_; }

 private:
  std::vector<TimeSeriesSample> samples_;
};

}  // namespace plowshare::dem
