#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dem/Observer.h"
#include "dem/Result.h"

namespace plowshare::dem {

struct Hdf5OutputSettings {
  std::string path;                 // results .h5; the XDMF file goes beside it (.xdmf)
  unsigned flush_every_samples = 50; // time-series rows are buffered this many samples
};

// Writes the layout of docs/dem-output.md: /timeseries/* (one row per sample, unit attributes),
// /snapshots/<index>/* (particle state sorted by id) and /final/* (always written on finish).
// The file is flushed at every snapshot and every flush_every_samples samples, so an
// interrupted run leaves a readable file up to the last flush.
class Hdf5Output : public Observer {
 public:
  static Result<std::unique_ptr<Hdf5Output>> create(const Hdf5OutputSettings& settings);
  ~Hdf5Output() override;

  void on_start(const Simulation& sim) override;
  void on_sample(const Simulation& sim) override;
  void on_snapshot(const Simulation& sim) override;
  void on_finish(const Simulation& sim) override;
  const std::string& error() const { return error_; }

 private:
  Hdf5Output() = default;
  struct Series {
    std::string name;
    std::string unit;
    int columns = 1;
    std::int64_t id = -1;
    std::vector<double> buffer;
  };
  void add_series(const std::string& name, const std::string& unit, int columns);
  void flush_series();
  void write_state(const Simulation& sim, const std::string& group);
  void write_xdmf() const;

  Hdf5OutputSettings settings_;
  std::int64_t file_ = -1;
  std::vector<Series> series_;
  std::size_t buffered_rows_ = 0;
  std::size_t written_rows_ = 0;
  struct SnapshotRecord {
    std::string group;
    double time_s;
    std::size_t count;
  };
  std::vector<SnapshotRecord> snapshots_;
  std::uint64_t last_snapshot_step_ = UINT64_MAX;
  bool finished_ = false;
  std::string error_;
};

}  // namespace plowshare::dem
