// Point-in-solid by ray parity, against solids whose inside is known.
#include <gtest/gtest.h>

#include <random>

#include "geometry/InsideTest.h"
#include "geometry/PlowshareBuilder.h"
#include "geometry/PlowshareParameters.h"
#include "geometry/Primitives.h"

namespace plowshare::geometry {
namespace {

TEST(InsideTest, BoxInsideIsTheBoxWhateverItsMeshing) {
  // make_box_mesh(centre, size, max edge): a finely meshed box, so rays meet many triangles.
  const Vec3 centre{0.1, -0.05, 0.02}, size{0.2, 0.1, 0.04};
  const InsideTest box(make_box_mesh(centre, size, 0.01));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  int inside = 0;
  for (int k = 0; k < 5000; ++k) {
    const Vec3 p{centre.x + u(rng) * size.x, centre.y + u(rng) * size.y, centre.z + u(rng) * size.z};
    const bool expected = std::abs(p.x - centre.x) < 0.5 * size.x && std::abs(p.y - centre.y) < 0.5 * size.y &&
                          std::abs(p.z - centre.z) < 0.5 * size.z;
    ASSERT_EQ(box.inside(p), expected) << p.x << " " << p.y << " " << p.z;
    inside += expected;
  }
  EXPECT_GT(inside, 1000);
  EXPECT_LT(inside, 4000);
}

TEST(InsideTest, TheBladesRodIsSolidAndTheAirAroundItIsNot) {
  const TriangleMesh blade = build_plowshare(preset_parameters("original"));
  const InsideTest solid(blade);
  // The rod runs along +x from the shaft, centred on y = z = 0 at rest.
  EXPECT_TRUE(solid.inside({0.08, 0.0, 0.0}));
  EXPECT_TRUE(solid.inside({0.12, 0.0, 0.0}));
  EXPECT_FALSE(solid.inside({0.08, 0.0, 0.05}));
  EXPECT_FALSE(solid.inside({0.08, 0.05, 0.0}));
  EXPECT_FALSE(solid.inside({0.3, 0.0, 0.0}));
}

}  // namespace
}  // namespace plowshare::geometry
