#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dem/Observer.h"
#include "dem/Result.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

struct Hdf5OutputSettings {
  std::string path;                 // results .h5; the XDMF file goes beside it (.xdmf)
  unsigned flush_every_samples = 50; // time-series rows are buffered this many samples
  // Reopen the file of a run continued from a checkpoint instead of creating it: on_restart
  // cuts it back to the rows and snapshots it held at the checkpoint.
  bool continue_existing = false;
};

// Writes the layout of docs/dem-output.md: /timeseries/* (one row per sample, unit attributes),
// /snapshots/<index>/* (particle state sorted by id, and each mesh's force map over the interval
// since the previous snapshot), /final/* (always written on finish; its force maps are means over
// the whole run) and /meshes/<name>/* (the surfaces the force maps are drawn on).
// The file is flushed at every snapshot and every flush_every_samples samples, so an
// interrupted run leaves a readable file up to the last flush. At a checkpoint it flushes and
// keeps its row and snapshot counts and force-map bases, so that a run continued from the
// checkpoint (continue_existing) goes on in the same file as if it had never stopped; what
// the file got after the checkpoint is cut off (the space of cut snapshots is not reclaimed).
class Hdf5Output : public Observer {
 public:
  static Result<std::unique_ptr<Hdf5Output>> create(const Hdf5OutputSettings& settings);
  ~Hdf5Output() override;

  void on_start(const Simulation& sim) override;
  void on_sample(const Simulation& sim) override;
  void on_snapshot(const Simulation& sim) override;
  void on_finish(const Simulation& sim) override;
  void on_checkpoint(const Simulation& sim, StateWriter& out) override;
  ErrorText on_restart(const Simulation& sim, StateReader& in) override;
  // The first write that failed (a full disk, a size limit), or a misuse; empty while all is well.
  const std::string& error() const { return error_; }
  ErrorText failure() const override {
    if (error_.empty()) return std::nullopt;
    return error_;
  }
  // Writes what is buffered and closes the file; the first failure of the run's writes or of
  // the close, naming the file. After it the object writes nothing more.
  ErrorText close();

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
  void add_mesh_shape(const Simulation& sim, std::size_t mesh);
  void flush_series();
  void note_failure(const std::string& what);
  void write_state(const Simulation& sim, const std::string& group);
  void write_xdmf();
  void write_mesh_surfaces(const Simulation& sim);
  void write_force_maps(const Simulation& sim, std::int64_t group, bool whole_run);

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
  // Triangle force and torque sums at the start and at the previous snapshot: force maps are
  // differences of the engine's running sums, so no other observer's reading is disturbed.
  struct MapBase {
    std::vector<Vec3> force, torque;
    std::uint64_t evaluations = 0;
  };
  std::vector<MapBase> map_at_start_, map_at_snapshot_;
  struct MeshShape {
    std::string name;
    std::size_t vertices = 0, triangles = 0;
    bool patches = false;
  };
  std::vector<MeshShape> mesh_shapes_;
  std::uint64_t last_snapshot_step_ = UINT64_MAX;
  bool finished_ = false;
  std::string error_;
};

}  // namespace plowshare::dem
