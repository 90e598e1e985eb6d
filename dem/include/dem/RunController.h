#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dem/InflowSource.h"
#include "dem/Observer.h"
#include "dem/Result.h"
#include "dem/Simulation.h"

namespace plowshare::dem {

// Cadences in simulated seconds (0 = never); they are rounded to whole steps.
struct RunSchedule {
  double end_time_s = 0.0;
  double sample_every_s = 0.0;
  double snapshot_every_s = 0.0;
  double checkpoint_every_s = 0.0;
  std::string checkpoint_path;
};

// Advances a simulation to the end time, applying inflows after every step and calling the
// observers at their cadences (a sample and a snapshot at the start, on_finish at the end).
class RunController {
 public:
  static Result<RunController> create(const RunSchedule& schedule);
  void add_observer(Observer* observer) { observers_.push_back(observer); }
  void add_inflow(InflowSource inflow) { inflows_.push_back(std::move(inflow)); }
  ErrorText run(Simulation& sim);
  // The step count at which run() stops for this schedule.
  static std::uint64_t step_count_to(const RunSchedule& schedule, const Simulation& sim);

 private:
  RunSchedule schedule_;
  std::vector<Observer*> observers_;
  std::vector<InflowSource> inflows_;
};

}  // namespace plowshare::dem
