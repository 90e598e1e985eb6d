// A cell run interrupted after a checkpoint and started again continues from it: the load
// history, the passes, the dispersion fit, the force map and the HDF5 file equal those of a run
// that never stopped, bit for bit, and that of a run without checkpoints; a checkpoint of other
// inputs is not taken up.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "../support/Hdf5Reading.h"
#include "design/PlowshareCell.h"
#include "design/PlowshareCellRun.h"
#include "design/PowderMaterial.h"
#include "geometry/PlowshareBuilder.h"
#include "geometry/PlowshareParameters.h"

namespace plowshare::design {
namespace {

namespace fs = std::filesystem;

// The tiny study's cell: 20 mm grains (about 420) and a 0.1 s ramp, one revolution after it.
PlowshareCell tiny_cell() {
  PlowshareCellInput in;
  in.material = library_powder("baking_soda");
  in.fidelity.particle_radius_m = 0.02;
  in.cell.shaft_acceleration_rad_s2 = 188.5;
  in.threads = 1;
  return build_plowshare_cell(geometry::build_plowshare(geometry::preset_parameters("original")), in);
}

CellRunSettings settings_in(const fs::path& dir, const std::string& tag) {
  CellRunSettings rs;
  rs.end_time_s = 0.65;
  rs.output_interval_s = 0.002;
  rs.snapshot_interval_s = 0.02;
  rs.revolutions = 1;
  rs.h5_path = dir / "run.h5";
  rs.checkpoint_path = dir / "run.checkpoint";
  rs.checkpoint_every_s = 0.1;
  rs.run_tag = tag;
  return rs;
}

using plowshare::test::read_h5_doubles;

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same_record(const CellRunRecord& a, const CellRunRecord& b) {
  ASSERT_GT(a.history.size(), 300u);
  EXPECT_TRUE(same_bits(a.history, b.history));
  ASSERT_EQ(a.passes.size(), 1u);
  ASSERT_EQ(b.passes.size(), 1u);
  EXPECT_EQ(a.passes[0].engaged_particles, b.passes[0].engaged_particles);
  EXPECT_EQ(a.passes[0].mean_abs_axial_displacement_m, b.passes[0].mean_abs_axial_displacement_m);
  EXPECT_TRUE(same_bits(a.mean_triangle_force_n, b.mean_triangle_force_n));
  ASSERT_EQ(a.dispersion.has_value(), b.dispersion.has_value());
  if (a.dispersion) {
    EXPECT_EQ(a.dispersion->coefficient_m2_s, b.dispersion->coefficient_m2_s);
  }
  EXPECT_EQ(a.steps, b.steps);
}

TEST(CellRunContinuation, AnInterruptedRunContinuesFromItsCheckpointBitwise) {
  const fs::path root = fs::temp_directory_path() / "plowshare-cell-continuation";
  fs::remove_all(root);
  fs::create_directories(root / "whole");
  fs::create_directories(root / "cut");
  const PlowshareCell cell = tiny_cell();

  const CellRunRecord whole = run_plowshare_cell(cell, settings_in(root / "whole", "inputs-a"));
  EXPECT_TRUE(whole.continued_at_s.empty());
  // Checkpoints are written where they leave the run's bits alone: the same run without any.
  fs::create_directories(root / "plain");
  CellRunSettings plain = settings_in(root / "plain", "inputs-a");
  plain.checkpoint_every_s = 0.0;
  expect_same_record(whole, run_plowshare_cell(cell, plain));
  EXPECT_FALSE(fs::exists(plain.checkpoint_path));

  // Interrupted at t = 0.45 s (an exception out of the progress report, as a stop would come at
  // any step): the checkpoint of 0.4 s is on disk, the HDF5 file holds rows past it.
  CellRunSettings cut = settings_in(root / "cut", "inputs-a");
  cut.progress_every_wall_s = 0.0;
  cut.progress = [](const CellProgress& p) {
    if (p.simulated_time_s > 0.45) throw std::runtime_error("interrupted");
  };
  EXPECT_THROW(run_plowshare_cell(cell, cut), std::runtime_error);
  ASSERT_TRUE(fs::exists(cut.checkpoint_path));
  ASSERT_GT(read_h5_doubles(cut.h5_path, "/timeseries/time").size(), 0u);

  cut.progress = nullptr;
  const CellRunRecord continued = run_plowshare_cell(cell, cut);
  ASSERT_EQ(continued.continued_at_s.size(), 1u);
  // Due at the fourth multiple of the cadence (0.1 s rounded to whole steps), written at the
  // first rebuild of the neighbour list from then on.
  EXPECT_GE(continued.continued_at_s[0], 0.4 - 2.0 * whole.time_step_s);
  EXPECT_LT(continued.continued_at_s[0], 0.45);
  EXPECT_TRUE(continued.warnings == whole.warnings);
  expect_same_record(whole, continued);
  for (const char* series : {"/timeseries/time", "/timeseries/kinetic_energy", "/timeseries/particle_contacts",
                             "/final/position", "/final/velocity"}) {
    const auto a = read_h5_doubles(root / "whole" / "run.h5", series);
    const auto b = read_h5_doubles(cut.h5_path, series);
    EXPECT_FALSE(a.empty()) << series;
    EXPECT_TRUE(same_bits(a, b)) << series;
  }

  // The checkpoint left beside the finished run carries other inputs' tag: it is not taken up,
  // the run starts again (and, from the same inputs as the whole run, ends as it did).
  const CellRunRecord other = run_plowshare_cell(cell, settings_in(root / "cut", "inputs-b"));
  EXPECT_TRUE(other.continued_at_s.empty());
  ASSERT_FALSE(other.warnings.empty());
  EXPECT_NE(other.warnings.back().find("belongs to other inputs"), std::string::npos) << other.warnings.back();
  EXPECT_NE(other.warnings.back().find("the run started again"), std::string::npos) << other.warnings.back();
  expect_same_record(whole, other);
  fs::remove_all(root);
}

}  // namespace
}  // namespace plowshare::design
