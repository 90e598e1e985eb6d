#pragma once
// Runs one design in the single-plowshare cell and records what the metrics need: the load
// history (interval means over every step of an output interval, so that maxima are not
// maxima of single-step noise), the axial positions of the particles at every rod-up instant
// with the particles the blade touched in between, axial snapshots for the dispersion fit, and
// the force map over the evaluated window (after the ramp).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "design/LateralTransport.h"
#include "design/PlowshareCell.h"
#include "design/PlowshareLoadMetrics.h"
#include "dem/Vec3.h"

namespace plowshare::design {

struct CellProgress {
  double simulated_time_s = 0.0;
  double end_time_s = 0.0;
  double particle_steps_per_s = 0.0;
  double seconds_left = 0.0;
  std::size_t particles = 0;
  // The blade's load history so far, valid during the call: a study reports each revolution's
  // figures as the revolution completes, long before the run ends.
  const std::vector<LoadSample>* load_history = nullptr;
};

struct CellRunSettings {
  double end_time_s = 0.0;
  double output_interval_s = 0.001;
  double snapshot_interval_s = 0.05;
  std::filesystem::path h5_path;  // empty: no file
  std::function<void(const CellProgress&)> progress;
  double progress_every_wall_s = 10.0;
  // Passes, snapshots and the force map stop after this many revolutions (0: to the end).
  int revolutions = 0;
  // Checkpoints every checkpoint_every_s simulated seconds (0: none) hold the engine's state
  // and everything measured so far. When the file exists beside an HDF5 file (h5_path) and
  // carries the same run_tag, the run continues from it instead of starting again; one that
  // cannot be continued (another tag, another set-up, a damaged file) is started again, with
  // a warning saying why. Checkpoints leave the run's bits alone (RunController writes them at
  // steps that rebuilt the neighbour list; only one forced after a whole interval without a
  // rebuild would not), and a continued run is bitwise identical to an uninterrupted one with
  // the same threads.
  std::filesystem::path checkpoint_path;
  double checkpoint_every_s = 0.0;
  std::string run_tag;
};

struct PatchForce {
  std::string patch;
  dem::Vec3 mean_force_n;  // particles on the patch, mean over the evaluated window
};

struct CellRunRecord {
  std::vector<LoadSample> history;
  std::vector<PassDisplacement> passes;
  std::optional<DispersionFit> dispersion;
  std::string dispersion_note;  // why there is none
  // Mean particle force per triangle over the evaluated window (rest frame of the blade).
  std::vector<dem::Vec3> mean_triangle_force_n;
  std::vector<PatchForce> patch_forces;
  std::size_t particles = 0;
  std::uint64_t steps = 0;
  double time_step_s = 0.0;
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;
  std::vector<std::string> warnings;
  // Simulated times at which the run continued from a checkpoint (empty: it ran in one go).
  std::vector<double> continued_at_s;
};

// Throws std::runtime_error when the engine refuses the cell or the run produces a
// non-finite load (with the simulated time).
CellRunRecord run_plowshare_cell(const PlowshareCell& cell, const CellRunSettings& settings);

}  // namespace plowshare::design
