#pragma once
// A run's revolutions as they complete, so that a run of hours shows its figures long before
// its end: each revolution's own values and the means over the revolutions so far, from the
// metric definitions of PlowshareLoadMetrics.h.
#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "design/PlowshareLoadMetrics.h"

namespace plowshare::design {

class RevolutionReport {
 public:
  RevolutionReport(std::string design, LoadMetricSettings settings)
      : design_(std::move(design)), settings_(settings) {}

  // One line to `out` for each revolution of `history` completed since the last call. A run
  // continued from a checkpoint in a new process starts a new report, which shows the
  // revolutions before the checkpoint again at its first call.
  void update(std::ostream& out, const std::vector<LoadSample>& history);

  std::size_t revolutions_reported() const { return reported_; }

 private:
  std::string design_;
  LoadMetricSettings settings_;
  std::size_t reported_ = 0;
};

}  // namespace plowshare::design
