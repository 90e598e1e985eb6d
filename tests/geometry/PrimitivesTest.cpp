// Analytic checks of the mesh metrics on shapes whose area and volume are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/MeshCheck.h"
#include "geometry/MeshMetrics.h"
#include "geometry/Primitives.h"

using namespace plowshare::geometry;

TEST(PrimitiveMetrics, BoxAreaVolumeAndCentroidAreExact) {
  const Vec3 centre{0.3, -0.1, 0.2};
  const Vec3 size{0.2, 0.1, 0.05};
  const TriangleMesh box = make_box_mesh(centre, size, 0.02);
  const MeshMetrics m = compute_mesh_metrics(box);
  EXPECT_NEAR(m.total_area_m2, 2 * (0.2 * 0.1 + 0.1 * 0.05 + 0.2 * 0.05), 1e-12);
  EXPECT_NEAR(m.volume_m3, 0.2 * 0.1 * 0.05, 1e-14);
  EXPECT_NEAR(m.centroid_m.x, centre.x, 1e-12);
  EXPECT_NEAR(m.centroid_m.y, centre.y, 1e-12);
  EXPECT_NEAR(m.centroid_m.z, centre.z, 1e-12);
  EXPECT_NEAR(m.axial_width_m, 0.1, 1e-12);
  EXPECT_TRUE(check_mesh(box).valid_solid());
}

TEST(PrimitiveMetrics, CylinderMatchesPolygonalPrismAndCircle) {
  const int n = 128;
  const double r = 0.25, length = 0.4;
  const TriangleMesh drum = make_drum_mesh(r, length, n);
  const MeshMetrics m = compute_mesh_metrics(drum);
  const double polygon_area = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
  const double polygon_perimeter = 2.0 * n * r * std::sin(std::numbers::pi / n);
  EXPECT_NEAR(m.volume_m3, polygon_area * length, 1e-12);
  EXPECT_NEAR(m.total_area_m2, 2 * polygon_area + polygon_perimeter * length, 1e-12);
  // ... and the polygon is within 0.05% of the circle at 128 segments.
  EXPECT_NEAR(m.volume_m3 / (std::numbers::pi * r * r * length), 1.0, 5e-4);
  EXPECT_NEAR(m.axial_width_m, length, 1e-12);
  EXPECT_NEAR(m.radial_max_m, r, 1e-12);
  const MeshCheckReport c = check_mesh(drum);
  EXPECT_TRUE(c.valid_solid()) << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_EQ(drum.patch_names.size(), 3u);
}

TEST(PrimitiveMetrics, RotatedBladeWidthFollowsItsAngle) {
  // A flat blade w wide (along the axis) and t thick, turned by theta about the radial axis:
  // its axial extent is w cos(theta) + t sin(theta).
  const double w = 0.12, t = 0.006;
  const TriangleMesh blade = make_box_mesh({0.2, 0.0, 0.0}, {0.07, w, t}, 0.01);
  for (double deg : {0.0, 15.0, 35.0, 60.0}) {
    const double theta = deg * std::numbers::pi / 180.0;
    TriangleMesh turned = blade;
    for (auto& v : turned.vertices) {
      const double y = v.y, z = v.z;
      v.y = std::cos(theta) * y - std::sin(theta) * z;
      v.z = std::sin(theta) * y + std::cos(theta) * z;
    }
    const MeshMetrics m = compute_mesh_metrics(turned);
    EXPECT_NEAR(m.axial_width_m, w * std::cos(theta) + t * std::sin(theta), 1e-12) << deg;
    EXPECT_NEAR(m.volume_m3, 0.07 * w * t, 1e-14);
  }
}

TEST(MeshCheckTest, FindsHolesFlipsAndCrossings) {
  TriangleMesh box = make_box_mesh({0, 0, 0}, {1, 1, 1}, 1.0);
  TriangleMesh open = box;
  open.triangles.pop_back();
  open.face_patch.pop_back();
  const auto holed = check_mesh(open);
  EXPECT_FALSE(holed.closed());
  EXPECT_EQ(holed.border_edges, 3u);
  EXPECT_FALSE(holed.valid_solid());

  TriangleMesh inward = box;
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  const auto flipped = check_mesh(inward);
  EXPECT_TRUE(flipped.closed());
  EXPECT_FALSE(flipped.outward_oriented());

  TriangleMesh two = box;
  two.append(make_box_mesh({0.5, 0.5, 0.5}, {1, 1, 1}, 1.0));
  const auto crossing = check_mesh(two);
  EXPECT_TRUE(crossing.closed());
  EXPECT_GT(crossing.self_intersecting_pairs, 0u);
  EXPECT_FALSE(crossing.valid_solid());
  EXPECT_EQ(crossing.connected_components, 2u);
}
