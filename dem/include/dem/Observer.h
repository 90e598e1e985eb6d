#pragma once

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
};

}  // namespace plowshare::dem
