// The full mixer's other parts: closed solids where they belong, pushing the right way.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/GeometryError.h"
#include "geometry/MeshCheck.h"
#include "geometry/MeshMetrics.h"
#include "geometry/MixerParts.h"

using namespace plowshare::geometry;

namespace {
// Area-weighted normal of a patch as (radial, axial, along the motion) at each face.
Vec3 area_weighted_normal(const TriangleMesh& m, const std::string& patch) {
  Vec3 sum{};
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    if (m.patch_of(f) != patch) continue;
    const auto& t = m.triangles[f];
    const Vec3 n = 0.5 * cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]);
    const Vec3 c = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
    const Vec3 radial = normalized(Vec3{c.x, 0.0, c.z});
    const Vec3 motion = cross(Vec3{0.0, 1.0, 0.0}, radial);
    sum += Vec3{dot(n, radial), n.y, dot(n, motion)};
  }
  return sum;
}

void expect_valid(const TriangleMesh& m, const std::string& what) {
  const auto c = check_mesh(m);
  EXPECT_TRUE(c.valid_solid()) << what << ": " << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_EQ(c.connected_components, 1u) << what;
}
}  // namespace

TEST(MixerParts, ScrapersHugTheWallAndPushTowardsTheMiddle) {
  ScraperParameters p;
  const double length = 0.78;
  const TriangleMesh near = build_scraper(p, length, true);
  const TriangleMesh far = build_scraper(p, length, false);
  expect_valid(near, "scraper at y = 0");
  expect_valid(far, "scraper at y = L");
  const MeshMetrics mn = compute_mesh_metrics(near), mf = compute_mesh_metrics(far);
  EXPECT_NEAR(mn.axial_min_m, p.end_clearance_m, 1e-3);
  EXPECT_NEAR(mf.axial_max_m, length - p.end_clearance_m, 1e-3);
  EXPECT_NEAR(mn.radial_max_m, p.drum_radius_m - p.clearance_m, 2e-4);
  EXPECT_NEAR(mn.volume_m3, mf.volume_m3, 1e-9);
  // The working face looks forward, along the motion, and towards the middle of the drum, at
  // the blade's angle.
  const Vec3 n_near = area_weighted_normal(near, "scraper_face");
  const Vec3 n_far = area_weighted_normal(far, "scraper_face");
  EXPECT_GT(n_near.y, 0.0);
  EXPECT_LT(n_far.y, 0.0);
  EXPECT_GT(n_near.z, 0.0);
  // The angle holds at the wall; nearer the shaft the same setback is a shorter arc, so the
  // blade's mean turn is that of its mid-height radius.
  const double r_out = p.drum_radius_m - p.clearance_m;
  EXPECT_NEAR(n_near.y / n_near.z,
              std::tan(p.angle_deg * std::numbers::pi / 180.0) * (r_out - 0.5 * p.height_m) / r_out, 0.01);
}

TEST(MixerParts, ChopperBladesReachTheirRadius) {
  ChopperParameters p;
  const TriangleMesh chopper = build_chopper(p);
  expect_valid(chopper, "chopper");
  double tip = 0.0;
  for (const auto& v : chopper.vertices) tip = std::max(tip, std::hypot(v.y, v.z));
  EXPECT_NEAR(tip, std::hypot(p.blade_radius_m, 0.5 * p.blade_width_m), 1e-9);
  ChopperParameters crowded = p;
  crowded.stacks = 8;
  EXPECT_THROW(build_chopper(crowded), GeometryError);
}

TEST(MixerParts, HopperVolumeIsTheFrustumShell) {
  HopperParameters p;
  const TriangleMesh hopper = build_hopper(p);
  expect_valid(hopper, "hopper");
  auto frustum = [&](double r1, double r2) {
    return std::numbers::pi * p.height_m / 3.0 * (r1 * r1 + r1 * r2 + r2 * r2);
  };
  const double t = p.wall_thickness_m;
  const double shell = frustum(p.bottom_radius_m + t, p.top_radius_m + t) - frustum(p.bottom_radius_m, p.top_radius_m);
  const double polygon = p.segments / (2 * std::numbers::pi) * std::sin(2 * std::numbers::pi / p.segments);
  EXPECT_NEAR(compute_mesh_metrics(hopper).volume_m3 / (shell * polygon), 1.0, 1e-6);
}

TEST(MixerParts, TheWholeMixerAsThePaperDescribesIt) {
  const MixerLayout layout;
  const auto parts = build_mixer(layout);
  ASSERT_EQ(parts.size(), 8u);
  int rotating = 0;
  for (const auto& part : parts) {
    expect_valid(part.mesh, part.name);
    rotating += part.rotates_with_shaft;
  }
  EXPECT_EQ(rotating, 5);  // shaft, two plowshares, two scrapers
  const MeshMetrics p1 = compute_mesh_metrics(parts[2].mesh), p2 = compute_mesh_metrics(parts[3].mesh);
  // 180 deg apart: their centroids lie on opposite sides of the shaft.
  EXPECT_LT(p1.centroid_m.x * p2.centroid_m.x + p1.centroid_m.z * p2.centroid_m.z, 0.0);
  MixerLayout bad = layout;
  bad.chopper_axial_position_m = 0.2;  // where the first plowshare sweeps
  try {
    build_mixer(bad);
    ADD_FAILURE() << "a chopper in a plowshare's path was accepted";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("would be hit by plowshare_1"), std::string::npos) << e.what();
  }
}
