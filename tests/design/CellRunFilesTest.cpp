// The run hash that decides whether a finished cell run is reused: the same inputs give the
// same hash, any change to what the engine is given gives another, the thread count none.
#include "design/CellRunFiles.h"

#include <gtest/gtest.h>

#include "design/PlowshareCell.h"
#include "design/PowderMaterial.h"
#include "geometry/PlowshareBuilder.h"
#include "geometry/PlowshareParameters.h"

namespace plowshare::design {
namespace {

struct TinyCell {
  geometry::TriangleMesh blade = geometry::build_plowshare(geometry::preset_parameters("original"));
  PlowshareCellInput input;
  PlowshareCell cell;
  TinyCell() {
    input.material = library_powder("baking_soda");
    input.fidelity.particle_radius_m = 0.02;
    input.threads = 1;
    cell = build_plowshare_cell(blade, input);
  }
  std::string hash() const { return cell_input_hash(blade, input, cell); }
};

TEST(CellRunFiles, TheRunHashFollowsEveryEngineInputButNotTheThreads) {
  TinyCell a;
  const std::string base = a.hash();
  EXPECT_EQ(base.size(), 16u);
  EXPECT_EQ(TinyCell().hash(), base);

  TinyCell threads;
  threads.cell.settings.threads = 2;
  EXPECT_EQ(threads.hash(), base);

  // Inputs the hash's own lines do not list; the engine's set-up digests see them.
  TinyCell precision;
  precision.cell.settings.models.precision = dem::LawPrecision::mixed;
  EXPECT_NE(precision.hash(), base);
  TinyCell rolling;
  rolling.cell.settings.models.rolling = dem::RollingModel::cdt;
  EXPECT_NE(rolling.hash(), base);
  TinyCell wall_friction;
  ASSERT_FALSE(wall_friction.cell.settings.wall_pairs.empty());
  wall_friction.cell.settings.wall_pairs[0].friction += 0.01;
  EXPECT_NE(wall_friction.hash(), base);
  TinyCell shaft;
  ASSERT_TRUE(shaft.cell.settings.meshes[shaft.cell.plowshare_mesh].rotation.has_value());
  shaft.cell.settings.meshes[shaft.cell.plowshare_mesh].rotation->final_omega_rad_s *= 1.01;
  EXPECT_NE(shaft.hash(), base);
}

}  // namespace
}  // namespace plowshare::design
