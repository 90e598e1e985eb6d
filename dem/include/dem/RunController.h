#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dem/InflowSource.h"
#include "dem/Observer.h"
#include "dem/Result.h"
#include "dem/Simulation.h"

namespace plowshare::dem {

// Cadences in simulated seconds (0 = never); they are rounded to whole steps. A checkpoint is
// due at each multiple of its cadence and written at the first step from then on whose
// neighbour list was rebuilt in that step (Simulation::list_built_at_this_step), so that
// writing it (which re-sorts and rebuilds) does not change the run: a run with checkpoints is
// bitwise identical to one without. Should no rebuild come within a further cadence interval
// (a bed at rest), it is written anyway, and the run's bits change from there.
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
  // Reads the checkpoint into `sim` and keeps the observers' states it holds: the next run()
  // hands each observer its state (on_restart instead of on_start), in the order they were
  // added, which must be the order of the run that wrote the file. Nothing is changed on error.
  ErrorText continue_from(const std::string& checkpoint_path, Simulation& sim);
  ErrorText run(Simulation& sim);
  // The step count at which run() stops for this schedule.
  static std::uint64_t step_count_to(const RunSchedule& schedule, const Simulation& sim);

 private:
  RunSchedule schedule_;
  std::vector<Observer*> observers_;
  std::vector<InflowSource> inflows_;
  bool continuing_ = false;
  std::vector<std::string> observer_states_;
  std::string continued_from_;
};

}  // namespace plowshare::dem
