// The canonical form depends on the surface only: the same blade listed in another vertex
// order, another triangle order and with other diagonals in its flat regions comes out
// bitwise identical, and the surface (area, volume, labels) is untouched.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>
#include <random>

#include "geometry/CanonicalMesh.h"
#include "geometry/MeshMetrics.h"
#include "geometry/PlowshareBuilder.h"
#include "geometry/PlowshareParameters.h"
#include "geometry/Primitives.h"

namespace plowshare::geometry {
namespace {

double signed_volume(const TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles) v += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]])) / 6.0;
  return v;
}

double labelled_area(const TriangleMesh& m, const std::string& patch) {
  double a = 0.0;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    if (m.patch_of(f) != patch) continue;
    const auto& t = m.triangles[f];
    a += 0.5 * norm(cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]));
  }
  return a;
}

// Same surface, scrambled: vertices and triangles permuted, triangles started at another
// corner, and every coplanar pair whose quad is convex flipped to its other diagonal.
TriangleMesh scrambled(const TriangleMesh& in, unsigned seed) {
  std::mt19937 rng(seed);
  TriangleMesh m = in;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> face_of;
  for (std::uint32_t f = 0; f < m.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) face_of[{m.triangles[f][k], m.triangles[f][(k + 1) % 3]}] = f;
  }
  std::vector<bool> touched(m.triangles.size(), false);
  int flips = 0;
  for (const auto& [e, f1] : face_of) {
    const auto [a, b] = e;
    const auto it = face_of.find({b, a});
    if (it == face_of.end()) continue;
    const std::uint32_t f2 = it->second;
    if (touched[f1] || touched[f2] || (m.is_labelled() && m.face_patch[f1] != m.face_patch[f2])) continue;
    auto third = [&](std::uint32_t f) {
      for (auto v : m.triangles[f])
        if (v != a && v != b) return v;
      return a;
    };
    const std::uint32_t c = third(f1), d = third(f2);
    const Vec3 &pa = m.vertices[a], &pb = m.vertices[b], &pc = m.vertices[c], &pd = m.vertices[d];
    // Only flips that keep the surface: all four corners on one plane, both new triangles
    // proper and facing the same way.
    const Vec3 n1 = normalized(cross(pa, pd) + cross(pd, pb) + cross(pb, pc) + cross(pc, pa));
    const double span = std::max({norm(pb - pa), norm(pc - pa), norm(pd - pa), norm(pc - pd)});
    const Vec3 centre = (pa + pb + pc + pd) / 4.0;
    bool flat = true;
    for (const Vec3* q : {&pa, &pb, &pc, &pd}) flat = flat && std::abs(dot(*q - centre, n1)) <= 1e-12 * span;
    if (!flat) continue;
    if (dot(cross(pd - pa, pc - pa), n1) <= 1e-6 * span * span || dot(cross(pb - pd, pc - pd), n1) <= 1e-6 * span * span) continue;
    if (rng() % 2) continue;
    m.triangles[f1] = {a, d, c};
    m.triangles[f2] = {d, b, c};
    touched[f1] = touched[f2] = true;
    ++flips;
  }
  EXPECT_GT(flips, 20);  // the blade has flat regions to scramble

  std::vector<std::uint32_t> perm(m.vertices.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), rng);
  TriangleMesh out;
  out.patch_names = m.patch_names;
  out.vertices.resize(m.vertices.size());
  for (std::size_t i = 0; i < perm.size(); ++i) out.vertices[perm[i]] = m.vertices[i];
  std::vector<std::uint32_t> faces(m.triangles.size());
  std::iota(faces.begin(), faces.end(), 0u);
  std::shuffle(faces.begin(), faces.end(), rng);
  for (auto f : faces) {
    auto t = m.triangles[f];
    std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
    out.triangles.push_back({perm[t[0]], perm[t[1]], perm[t[2]]});
    if (m.is_labelled()) out.face_patch.push_back(m.face_patch[f]);
  }
  return out;
}

TEST(CanonicalMesh, SameSurfaceGivesTheSameMeshWhateverTheListingOrDiagonals) {
  const TriangleMesh blade = build_plowshare(preset_parameters("variant2"));
  const TriangleMesh first = canonical_mesh(scrambled(blade, 1));
  const TriangleMesh second = canonical_mesh(scrambled(blade, 2));
  ASSERT_EQ(first.vertices.size(), blade.vertices.size());
  EXPECT_EQ(first.vertices, second.vertices);
  EXPECT_EQ(first.triangles, second.triangles);
  EXPECT_EQ(first.face_patch, second.face_patch);
  // The builder's own output is already canonical.
  EXPECT_EQ(canonical_mesh(blade).triangles, blade.triangles);
  // The surface is the same: volume and the area of every patch.
  EXPECT_NEAR(signed_volume(first), signed_volume(blade), 1e-12 * std::abs(signed_volume(blade)));
  for (const auto& patch : blade.patch_names) {
    EXPECT_NEAR(labelled_area(first, patch), labelled_area(blade, patch), 1e-12) << patch;
  }
}

TEST(CanonicalMesh, CocircularSquaresGetOneDiagonalChoice) {
  // A box's faces are squares: both diagonals are Delaunay, the tie-break picks one, the
  // same for either starting diagonal.
  const TriangleMesh box = make_box_mesh({0, 0, 0}, {0.1, 0.2, 0.3}, 0.01);
  const TriangleMesh a = canonical_mesh(box);
  const TriangleMesh b = canonical_mesh(scrambled(box, 7));
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangles.size(), box.triangles.size());
}

}  // namespace
}  // namespace plowshare::geometry

namespace plowshare::geometry {
namespace {

TEST(CanonicalMesh, TheSameBladeBuiltAgainIsBitwiseTheSame) {
  // CGAL's corefinement follows memory order; allocations in between change it.
  const TriangleMesh first = build_plowshare(preset_parameters("variant2"));
  std::vector<std::unique_ptr<std::vector<double>>> clutter;
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 1000; ++j) clutter.push_back(std::make_unique<std::vector<double>>(std::size_t(j % 97 + 1)));
    const TriangleMesh again = build_plowshare(preset_parameters("variant2"));
    EXPECT_EQ(again.vertices, first.vertices) << k;
    EXPECT_EQ(again.triangles, first.triangles) << k;
    EXPECT_EQ(again.face_patch, first.face_patch) << k;
  }
}

}  // namespace
}  // namespace plowshare::geometry
