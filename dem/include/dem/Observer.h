#pragma once

#include "dem/Result.h"
#include "dem/StateBytes.h"

namespace plowshare::dem {

class Simulation;

// Listens to a run without the engine knowing who listens. Called by RunController outside
// the hot loop, so a virtual interface costs nothing that matters (on_step: one call per
// observer and step, for measurements that average over every step of an interval).
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_start(const Simulation&) {}
  virtual void on_step(const Simulation&) {}
  virtual void on_sample(const Simulation&) {}
  virtual void on_snapshot(const Simulation&) {}
  virtual void on_finish(const Simulation&) {}
  // Checkpoints (RunController's cadence): what the observer has measured so far goes into the
  // same file as the engine's state, after every other call of that step. A run continued from
  // the checkpoint calls on_restart with those bytes instead of on_start; an error there stops
  // the run before its first step. An observer without state of its own starts afresh.
  virtual void on_checkpoint(const Simulation&, StateWriter&) {}
  virtual ErrorText on_restart(const Simulation& sim, StateReader&) {
    on_start(sim);
    return std::nullopt;
  }
  // A failure that makes going on pointless (an output that can no longer be written): the
  // run stops with it at the next sample, snapshot or checkpoint.
  virtual ErrorText failure() const { return std::nullopt; }
};

}  // namespace plowshare::dem
