#include "dem/RunController.h"

#include <cmath>
#include <csignal>
#include <cstdlib>

#include "dem/Checkpoint.h"

namespace plowshare::dem {

Result<RunController> RunController::create(const RunSchedule& schedule) {
  using R = Result<RunController>;
  if (!(schedule.end_time_s >= 0.0)) return R::failure("end time must be >= 0");
  if (schedule.sample_every_s < 0 || schedule.snapshot_every_s < 0 ||
      schedule.checkpoint_every_s < 0)
    return R::failure("output intervals must be >= 0");
  if (schedule.checkpoint_every_s > 0 && schedule.checkpoint_path.empty())
    return R::failure("checkpoints need a checkpoint path");
  RunController c;
  c.schedule_ = schedule;
  return c;
}

std::uint64_t RunController::step_count_to(const RunSchedule& schedule, const Simulation& sim) {
  return std::uint64_t(std::llround((schedule.end_time_s - sim.settings().start_time_s) / sim.time_step_s()));
}

ErrorText RunController::continue_from(const std::string& checkpoint_path, Simulation& sim) {
  std::vector<std::string> states;
  if (auto e = read_checkpoint(checkpoint_path, sim, &states)) return e;
  continuing_ = true;
  observer_states_ = std::move(states);
  continued_from_ = checkpoint_path;
  return std::nullopt;
}

namespace {
// An O(N) scan every this many steps costs well under 1 % of the steps between.
constexpr std::uint64_t kStateCheckEverySteps = 64;
}  // namespace

ErrorText RunController::run(Simulation& sim) {
  const double dt = sim.time_step_s();
  auto every = [dt](double interval) -> std::uint64_t {
    return interval > 0.0 ? std::max<std::uint64_t>(1, std::llround(interval / dt)) : 0;
  };
  const std::uint64_t sample = every(schedule_.sample_every_s);
  const std::uint64_t snapshot = every(schedule_.snapshot_every_s);
  const std::uint64_t checkpoint = every(schedule_.checkpoint_every_s);
  const std::uint64_t last = step_count_to(schedule_, sim);
  // A short first step makes forces, contacts and loads of the initial state available.
  if (continuing_) {
    if (observer_states_.size() != observers_.size())
      return "checkpoint '" + continued_from_ + "' holds the states of " + std::to_string(observer_states_.size()) +
             " observers, this run has " + std::to_string(observers_.size());
    for (std::size_t k = 0; k < observers_.size(); ++k) {
      StateReader in(observer_states_[k]);
      if (auto e = observers_[k]->on_restart(sim, in)) return "checkpoint '" + continued_from_ + "': " + *e;
    }
    continuing_ = false;
    observer_states_.clear();
  } else {
    for (auto* o : observers_) o->on_start(sim);
  }
  const bool fresh = sim.step_count() == 0;
  // The step its next checkpoint fell due (0: none due). Right after a checkpoint none is due,
  // so a run continued from one goes on as the run that wrote it.
  std::uint64_t checkpoint_due_since = 0;
  // Fault injection for the tests of an interrupted run: PLOWSHARE_FAULT_KILL_AFTER_CHECKPOINT=N
  // kills the process (SIGKILL, as kill -9) right after its N-th checkpoint is on disk, so that
  // a test of continuing meets the same state every time instead of racing a kill from outside.
  const char* fault = std::getenv("PLOWSHARE_FAULT_KILL_AFTER_CHECKPOINT");
  const long kill_after_checkpoint = fault ? std::strtol(fault, nullptr, 10) : 0;
  long checkpoints_written = 0;
  while (sim.step_count() < last) {
    sim.step();
    for (const auto& inflow : inflows_) inflow.apply(sim);
    const std::uint64_t k = sim.step_count();
    const bool sample_now = sample && (k % sample == 0 || (fresh && k == 1));
    const bool snapshot_now = snapshot && k % snapshot == 0;
    if (checkpoint && k % checkpoint == 0 && checkpoint_due_since == 0) checkpoint_due_since = k;
    const bool checkpoint_now = checkpoint_due_since > 0 && k < last &&
                                (sim.list_built_at_this_step() || k - checkpoint_due_since >= checkpoint);
    // A scan of the state now and then, and before anything is written or the run ends: a run
    // that blew up stops with the step and the particle named, not after hours of NaN; and an
    // observer that can no longer write stops the run at its next write.
    const bool writes = sample_now || snapshot_now || checkpoint_now || k == last;
    if (writes || k % kStateCheckEverySteps == 0)
      if (auto e = sim.non_finite_state()) return e;
    if (writes)
      for (auto* o : observers_)
        if (auto e = o->failure()) return e;
    for (auto* o : observers_) o->on_step(sim);
    if (sample_now)
      for (auto* o : observers_) o->on_sample(sim);
    if (snapshot_now)
      for (auto* o : observers_) o->on_snapshot(sim);
    if (checkpoint_now) {
      checkpoint_due_since = 0;
      std::vector<std::string> states;
      for (auto* o : observers_) {
        StateWriter w;
        o->on_checkpoint(sim, w);
        states.push_back(w.bytes());
      }
      if (auto e = write_checkpoint(sim, schedule_.checkpoint_path, states)) return e;
      ++checkpoints_written;
      if (checkpoints_written == kill_after_checkpoint) std::raise(SIGKILL);
    }
  }
  for (auto* o : observers_) o->on_finish(sim);
  for (auto* o : observers_)
    if (auto e = o->failure()) return e;
  return std::nullopt;
}

}  // namespace plowshare::dem
