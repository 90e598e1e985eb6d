// The Lacey index of the paper's eqs. 5-10 on constructed states whose answer is known in
// closed form: segregated halves (M = 0), a checkerboard at the voxel size (pure voxels, M = 0)
// and at half of it (S^2 = 0, M = 1 / (1 - 1/N)), a random mixture at the shuffled floor
// (M about 1 - 1/n for n grains a voxel), and grains in the hopper, which move phi_m and
// nothing else.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "design/mixer/LaceyIndex.h"

using namespace plowshare::design::mixer;
using plowshare::dem::Vec3;

namespace {

// A drum along +y from the origin, 0.25 m in radius and 0.4 m long: its box starts at
// (-0.25, 0, -0.25), so 50 mm voxels have edges at -0.25, -0.20, ... in x and z.
plowshare::dem::Region drum() { return mixing_chamber({0, 0, 0}, {0, 1, 0}, 0.25, 0.4); }

// One grain at every point of a lattice of spacing h inside the drum, offset half a step so
// that no grain sits on a voxel face; `reference(x)` picks its component.
template <typename Pick>
std::vector<MixingGrain> lattice(double h, Pick reference) {
  std::vector<MixingGrain> g;
  const auto c = drum();
  for (double x = -0.25 + 0.5 * h; x < 0.25; x += h)
    for (double y = 0.5 * h; y < 0.4; y += h)
      for (double z = -0.25 + 0.5 * h; z < 0.25; z += h) {
        const Vec3 p{x, y, z};
        if (c.contains(p)) g.push_back({p, 1e-6, reference(p)});
      }
  return g;
}

}  // namespace

TEST(LaceyIndex, SegregatedHalvesGiveZero) {
  // Split at y = 0.2 m, a voxel face: every voxel holds one component.
  const auto grains = lattice(0.01, [](const Vec3& p) { return p.y < 0.2; });
  const LaceyResult r = lacey_index(grains, drum(), 0.05);
  ASSERT_TRUE(r.index);
  EXPECT_NEAR(r.phi_m, 0.5, 1e-12);
  EXPECT_NEAR(r.variance, r.segregated_variance, 1e-12);
  EXPECT_NEAR(*r.index, 0.0, 1e-12);
  EXPECT_NEAR(r.voxel_origin_m.x, -0.25, 1e-12);
  EXPECT_NEAR(r.voxel_origin_m.z, -0.25, 1e-12);
}

TEST(LaceyIndex, ACheckerboardAtTheVoxelSizeIsSegregatedAndAtHalfOfItMixed) {
  auto checker = [](double size) {
    return [size](const Vec3& p) {
      const long i = long(std::floor((p.x + 0.25) / size)), j = long(std::floor(p.y / size)),
                 k = long(std::floor((p.z + 0.25) / size));
      return (i + j + k) % 2 == 0;
    };
  };
  const LaceyResult coarse = lacey_index(lattice(0.01, checker(0.05)), drum(), 0.05);
  ASSERT_TRUE(coarse.index);
  EXPECT_NEAR(*coarse.index, 0.0, 1e-12);
  // Half the voxel size: each voxel holds equal volumes of both, phi_i = 1/2 everywhere.
  const auto fine_grains = lattice(0.005, checker(0.025));
  const LaceyResult fine = lacey_index(fine_grains, drum(), 0.05);
  ASSERT_TRUE(fine.index);
  // Voxels the drum's wall cuts hold unequal halves; the full voxels dominate.
  EXPECT_LT(fine.variance, 0.02 * fine.segregated_variance);
  EXPECT_GT(*fine.index, 0.98);
  // With every voxel whole (a cube of eight voxels near the axis of a wide drum, whose box
  // starts at x, z = -10 m: voxel faces at 0, 0.05, 0.1) S^2 is exactly 0: M = 1 / (1 - 1/N).
  auto wide = drum();
  wide.radius_m = 10.0;
  std::vector<MixingGrain> box;
  for (double x = 0.0025; x < 0.1; x += 0.005)
    for (double y = 0.0025; y < 0.1; y += 0.005)
      for (double z = 0.0025; z < 0.1; z += 0.005) box.push_back({{x, y, z}, 1e-6, checker(0.025)({x, y, z})});
  const LaceyResult exact = lacey_index(box, wide, 0.05);
  ASSERT_TRUE(exact.index);
  EXPECT_NEAR(exact.variance, 0.0, 1e-15);
  EXPECT_NEAR(*exact.index, 1.0 / (1.0 - 1.0 / double(box.size())), 1e-12);
}

TEST(LaceyIndex, ARandomMixtureSitsAtTheShuffledFloor) {
  std::mt19937_64 rng(7);
  std::bernoulli_distribution coin(0.4);
  const auto grains = lattice(0.01, [&](const Vec3&) { return coin(rng); });
  const LaceyResult r = lacey_index(grains, drum(), 0.05);
  const LaceyResult floor = shuffled_lacey_floor(grains, drum(), 0.05, 11);
  ASSERT_TRUE(r.index && floor.index);
  EXPECT_NEAR(floor.phi_m, r.phi_m, 1e-12);
  EXPECT_EQ(floor.chamber_grains, r.chamber_grains);
  // About 125 grains a full voxel: E[S^2] = S_0^2 / n, so M is near 1 - 1/n, and the measured
  // mixture's index is that of its own shuffle within the spread of such estimates.
  const double grains_per_voxel = double(r.chamber_grains) / double(r.occupied_voxels);
  EXPECT_NEAR(*r.index, 1.0 - 1.0 / grains_per_voxel, 0.01) << grains_per_voxel;
  EXPECT_NEAR(*r.index, *floor.index, 0.01);
  EXPECT_LT(*r.index, 1.0);
  // A segregated state's shuffle is mixed: the floor does not depend on the order it came in.
  const auto halves = lattice(0.01, [](const Vec3& p) { return p.y < 0.2; });
  const LaceyResult shuffled = shuffled_lacey_floor(halves, drum(), 0.05, 11);
  EXPECT_NEAR(*shuffled.index, *floor.index, 0.02);
}

TEST(LaceyIndex, GrainsInTheHopperMovePhiMAndNothingElse) {
  const auto chamber_grains = lattice(0.01, [](const Vec3& p) { return p.x < 0.0; });
  const LaceyResult without = lacey_index(chamber_grains, drum(), 0.05);
  auto with = chamber_grains;
  const double hopper_volume = 0.25 * double(chamber_grains.size()) * 1e-6;
  for (int k = 0; k < 100; ++k) with.push_back({{0.0, 0.2, 0.4 + 0.001 * k}, hopper_volume / 100.0, true});
  const LaceyResult r = lacey_index(with, drum(), 0.05);
  EXPECT_EQ(r.chamber_grains, without.chamber_grains);
  EXPECT_EQ(r.occupied_voxels, without.occupied_voxels);
  // phi_m over the whole batch, hopper included.
  double a = 0.0, total = 0.0;
  for (const auto& g : with) total += g.volume_m3, a += g.reference ? g.volume_m3 : 0.0;
  EXPECT_NEAR(r.phi_m, a / total, 1e-12);
  EXPECT_NE(r.phi_m, without.phi_m);
  // The voxels left of x = 0 hold only A, the others only B (x = 0 is a voxel face), so with
  // f the chamber's volume fraction of A, S^2 = f (1 - phi_m)^2 + (1 - f) phi_m^2: the same
  // voxels, read against the batch's phi_m.
  double chamber_a = 0.0, chamber_total = 0.0;
  for (const auto& g : chamber_grains) chamber_total += g.volume_m3, chamber_a += g.reference ? g.volume_m3 : 0.0;
  const double f = chamber_a / chamber_total;
  for (const LaceyResult* x : {&r, &without})
    EXPECT_NEAR(x->variance, f * (1.0 - x->phi_m) * (1.0 - x->phi_m) + (1.0 - f) * x->phi_m * x->phi_m, 1e-12);
  EXPECT_EQ(r.random_variance, r.segregated_variance / double(r.chamber_grains));
}

TEST(LaceyIndex, AnEmptyChamberHasNoIndexAndOneComponentIsRefused) {
  std::vector<MixingGrain> hopper_only = {{{0, 0.2, 0.5}, 1e-6, true}, {{0, 0.2, 0.6}, 1e-6, false}};
  const LaceyResult empty = lacey_index(hopper_only, drum(), 0.05);
  EXPECT_FALSE(empty.index);
  EXPECT_EQ(empty.chamber_grains, 0u);
  EXPECT_THROW(lacey_index(lattice(0.02, [](const Vec3&) { return true; }), drum(), 0.05), std::invalid_argument);
  EXPECT_THROW(lacey_index(hopper_only, drum(), 0.0), std::invalid_argument);
  hopper_only[0].volume_m3 = NAN;
  EXPECT_THROW(lacey_index(hopper_only, drum(), 0.05), std::invalid_argument);
}

TEST(LaceyIndex, TheVarianceIsWeightedByTheVolumeInEachVoxel) {
  // Voxel 1: nine grains of A and one of B (phi = 0.9, V = 10); voxel 2: one of each (phi =
  // 0.5, V = 2); phi_m = 10/12. Weighted: S^2 = (10 (0.9 - 5/6)^2 + 2 (0.5 - 5/6)^2) / 12 =
  // 1/45; unweighted it would be 0.0578.
  std::vector<MixingGrain> g;
  for (int k = 0; k < 10; ++k) g.push_back({{-0.22 + 0.002 * k, 0.02, -0.02}, 1.0, k < 9});
  g.push_back({{-0.12, 0.02, -0.02}, 1.0, true});
  g.push_back({{-0.11, 0.02, -0.02}, 1.0, false});
  const LaceyResult r = lacey_index(g, drum(), 0.05);
  EXPECT_EQ(r.occupied_voxels, 2u);
  EXPECT_NEAR(r.phi_m, 10.0 / 12.0, 1e-12);
  EXPECT_NEAR(r.variance, 1.0 / 45.0, 1e-12);
  EXPECT_NEAR(r.relative_standard_deviation, std::sqrt(1.0 / 45.0) / (10.0 / 12.0), 1e-12);
  const double s0 = (10.0 / 12.0) * (2.0 / 12.0);
  EXPECT_NEAR(*r.index, (s0 - 1.0 / 45.0) / (s0 - s0 / 12.0), 1e-12);
}
