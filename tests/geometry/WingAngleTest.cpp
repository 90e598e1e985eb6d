// What sweep_angle_deg means for the split of a wing's push into sideways and forward parts.
// A frictionless push along a wing's face normal n has lateral / tangential force
// = |n . axis| / (n . motion). The wing is the developed plane b = |a| tan(sweep) + h tan(tilt)
// with b an arc length on the outer-edge circle (radius r_out); at radius rho the true arc
// length is b rho / r_out, so the face's normal gives tan(sweep) rho / r_out: tan(sweep) at
// the outer edge, less further in. With the moment arm rho, a frictionless wing's lateral force
// per moment is tan(sweep) / r_out wherever it is pushed: the bound on the paper's Table 3 in
// docs/measurements.md rests on this.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/PlowshareBuilder.h"
#include "geometry/PlowshareParameters.h"

using namespace plowshare::geometry;

namespace {

// Area-weighted means over the wings' working faces (flat triangles on a curved surface: a
// triangle's normal and its centre's radius disagree by about 2 %, alternately up and down).
struct WingNormalRatio {
  double ratio = 0.0;             // of |n.y| / (n.motion)
  double expected = 0.0;          // of tan(sweep) rho / r_out
  double outer_edge_ratio = 0.0;  // of |n.y| / (n.motion) within 5 mm of the outer edge
  std::size_t faces = 0;
};

WingNormalRatio wing_normal_ratio(const PlowshareParameters& p) {
  const TriangleMesh mesh = build_plowshare(p);
  const double r_out = p.drum_radius_m - p.clearance_m;
  const double tan_sweep = std::tan(p.sweep_angle_deg * M_PI / 180.0);
  WingNormalRatio out;
  double area_sum = 0.0;
  double edge_sum = 0.0;
  double edge_area = 0.0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    if (mesh.patch_of(f) != "left_face" && mesh.patch_of(f) != "right_face") continue;
    const auto& t = mesh.triangles[f];
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const Vec3 n = cross(b - a, c - a);  // outward: the working side faces the powder
    const Vec3 centre = (a + b + c) / 3.0;
    // The shaft turns positively about +y: a point moves along (z, 0, -x).
    const double rho = std::hypot(centre.x, centre.z);
    const Vec3 motion{centre.z / rho, 0.0, -centre.x / rho};
    const double forward = dot(n, motion);
    EXPECT_GT(forward, 0.0) << "face " << f << " of " << mesh.patch_of(f) << " faces backwards";
    const double ratio = std::fabs(n.y) / forward;
    const double area = 0.5 * norm(n);
    out.ratio += ratio * area;
    out.expected += tan_sweep * rho / r_out * area;
    area_sum += area;
    if (r_out - rho < 0.005) {
      edge_sum += ratio * area;
      edge_area += area;
    }
    ++out.faces;
  }
  out.ratio /= area_sum;
  out.expected /= area_sum;
  out.outer_edge_ratio = edge_area > 0.0 ? edge_sum / edge_area : 0.0;
  return out;
}

}  // namespace

TEST(WingAngle, FaceNormalSplitsThePushAsTheSweepAngleFromTheAxisSays) {
  for (double sweep_deg : {20.0, 35.0, 55.0}) {
    PlowshareParameters p = preset_parameters("original");
    p.sweep_angle_deg = sweep_deg;
    const WingNormalRatio r = wing_normal_ratio(p);
    ASSERT_GT(r.faces, 50u) << sweep_deg;
    EXPECT_NEAR(r.ratio / r.expected, 1.0, 0.005) << sweep_deg;
    // Near the outer edge, tan(sweep) itself (0.01 % measured).
    const double tan_sweep = std::tan(sweep_deg * M_PI / 180.0);
    EXPECT_NEAR(r.outer_edge_ratio / tan_sweep, 1.0, 0.01) << sweep_deg;
  }
}
