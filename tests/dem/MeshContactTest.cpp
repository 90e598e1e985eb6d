// Sphere-triangle contact pieces: the closest-point classification, the one-contact rule across
// shared edges and vertices, and the broad-phase grid, against analytic answers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem/MeshContactFilter.h"
#include "dem/MeshWall.h"
#include "dem/TriangleGrid.h"
#include "dem/TriangleMeshTopology.h"
#include "dem/TrianglePoint.h"

using namespace plowshare::dem;

namespace {
struct Mesh {
  std::vector<Vec3> v;
  std::vector<std::array<std::uint32_t, 3>> t;
};

// The square [0, L] x [0, L] at z = 0, n x n cells, two triangles each, normals +z.
Mesh plane(double L, int n) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.v.push_back({L * i / n, L * j / n, 0.0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.t.push_back({a, b, d});
      m.t.push_back({a, d, c});
    }
  return m;
}

std::vector<MeshContactCandidate> contacts(const Mesh& m, const TriangleMeshTopology& topo,
                                           const TriangleGrid& grid, const Vec3& centre, double r) {
  std::vector<std::uint32_t> near;
  grid.query(centre, r, near);
  std::vector<MeshContactCandidate> c;
  for (auto tri : near) {
    const auto& f = m.t[tri];
    const TrianglePoint q = closest_point_on_triangle(centre, m.v[f[0]], m.v[f[1]], m.v[f[2]]);
    const double d = norm(centre - q.point);
    if (d < r) c.push_back({tri, q.feature, q.point, d});
  }
  c.resize(filter_mesh_contacts(topo, c, 1e-9 * r));
  return c;
}
}  // namespace

TEST(TrianglePoint, RegionsOfARightTriangle) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  auto q = closest_point_on_triangle({0.2, 0.3, 0.5}, a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::face);
  EXPECT_NEAR(norm(q.point - Vec3{0.2, 0.3, 0.0}), 0.0, 1e-15);
  q = closest_point_on_triangle({0.5, -1.0, 0.2}, a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::edge_ab);
  EXPECT_NEAR(norm(q.point - Vec3{0.5, 0.0, 0.0}), 0.0, 1e-15);
  q = closest_point_on_triangle({1.0, 1.0, 0.0}, a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::edge_bc);
  EXPECT_NEAR(norm(q.point - Vec3{0.5, 0.5, 0.0}), 0.0, 1e-15);
  q = closest_point_on_triangle({-1.0, 0.5, 3.0}, a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::edge_ca);
  q = closest_point_on_triangle({-1.0, -1.0, 0.0}, a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::vertex_a);
  q = closest_point_on_triangle({2.0, -0.5, 0.0}, a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::vertex_b);
  q = closest_point_on_triangle({-0.2, 3.0, 1.0}, a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::vertex_c);
}

TEST(TrianglePoint, NoSampledPointOfTheTriangleIsCloser) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
    const Vec3 p{u(rng), u(rng), u(rng)};
    const double d = norm(p - closest_point_on_triangle(p, a, b, c).point);
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; i + j <= 40; ++j) {
        const Vec3 s = a + (b - a) * (i / 40.0) + (c - a) * (j / 40.0);
        ASSERT_LE(d, norm(p - s) + 1e-12);
      }
  }
}

TEST(MeshContactFilter, OneContactOnACoarseOrFinePlaneWherever) {
  const double r = 0.002;
  for (int cells : {1, 4, 25}) {
    const Mesh m = plane(0.05, cells);
    const TriangleMeshTopology topo(m.t, m.v.size());
    const TriangleGrid grid(m.v, m.t, 0.004, 0.0);
    std::mt19937 rng(cells);
    std::uniform_real_distribution<double> u(0.005, 0.045), h(0.2 * r, 0.99 * r);
    std::vector<Vec3> centres;
    for (int k = 0; k < 300; ++k) centres.push_back({u(rng), u(rng), h(rng)});
    // Exactly over an edge, a diagonal and a vertex.
    const double cell = 0.05 / cells;
    const double mid = cell * (cells / 2) + (cells == 1 ? 0.5 * cell : 0.0);
    centres.push_back({mid, 0.0213, 0.5 * r});
    centres.push_back({0.0213, mid, 0.5 * r});
    centres.push_back({mid, mid, 0.5 * r});
    centres.push_back({0.0111, 0.0111, 0.5 * r});
    for (const auto& p : centres) {
      const auto c = contacts(m, topo, grid, p, r);
      ASSERT_EQ(c.size(), 1u) << cells << " cells at (" << p.x << ", " << p.y << ")";
      EXPECT_NEAR(c[0].distance_m, p.z, 1e-15);
      EXPECT_NEAR(norm(c[0].point - Vec3{p.x, p.y, 0.0}), 0.0, 1e-12);
    }
  }
}

TEST(MeshContactFilter, ConcaveCornerGivesTwoAndConvexEdgeOne) {
  // An L: floor z = 0 (x in [0, 1]) and wall x = 0 (z in [0, 1]), y in [0, 1].
  Mesh l;
  l.v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}};
  l.t = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}};
  const TriangleMeshTopology lt(l.t, l.v.size());
  const TriangleGrid lg(l.v, l.t, 0.25, 0.0);
  const auto corner = contacts(l, lt, lg, {0.08, 0.5, 0.08}, 0.1);
  EXPECT_EQ(corner.size(), 2u);
  // A ridge: the floor folded down along x = 1 (convex edge); a sphere beyond the edge sees
  // only the edge.
  Mesh ridge;
  ridge.v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, -1}, {1, 1, -1}};
  ridge.t = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
  const TriangleMeshTopology rt(ridge.t, ridge.v.size());
  const TriangleGrid rg(ridge.v, ridge.t, 0.25, 0.0);
  const Vec3 p{1.05, 0.5, 0.05};
  const auto edge = contacts(ridge, rt, rg, p, 0.1);
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_TRUE(is_edge(edge[0].feature));
  EXPECT_NEAR(edge[0].distance_m, std::sqrt(2.0) * 0.05, 1e-14);
}

TEST(TriangleGrid, FindsEveryTriangleWithinReach) {
  const Mesh m = plane(0.3, 12);
  const TriangleGrid grid(m.v, m.t, 0.01, 0.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.02, 0.32), z(-0.01, 0.01);
  std::vector<std::uint32_t> found;
  for (int k = 0; k < 500; ++k) {
    const Vec3 p{u(rng), u(rng), z(rng)};
    const double r = 0.004;
    grid.query(p, r, found);
    for (std::uint32_t t = 0; t < m.t.size(); ++t) {
      const auto& f = m.t[t];
      const double d = norm(p - closest_point_on_triangle(p, m.v[f[0]], m.v[f[1]], m.v[f[2]]).point);
      if (d < r) {
        ASSERT_TRUE(std::binary_search(found.begin(), found.end(), t));
      }
    }
  }
}

TEST(MeshContactFilter, ConvexCornerOfABoxGivesOneVertexContact) {
  Mesh box;
  for (int k = 0; k < 8; ++k) box.v.push_back({double(k & 1), double(k >> 1 & 1), double(k >> 2 & 1)});
  box.t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
           {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const TriangleMeshTopology topo(box.t, box.v.size());
  const TriangleGrid grid(box.v, box.t, 0.5, 0.0);
  const auto corner = contacts(box, topo, grid, {1.05, 1.05, 1.05}, 0.1);
  ASSERT_EQ(corner.size(), 1u);
  EXPECT_TRUE(is_vertex(corner[0].feature));
  EXPECT_NEAR(corner[0].distance_m, std::sqrt(3.0) * 0.05, 1e-14);
  // Over the middle of the top face: one face contact; beside the top edge: one edge contact.
  EXPECT_EQ(contacts(box, topo, grid, {0.5, 0.5, 1.05}, 0.1).size(), 1u);
  const auto edge = contacts(box, topo, grid, {0.5, 1.04, 1.04}, 0.1);
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_TRUE(is_edge(edge[0].feature));
}

TEST(MeshWall, ValidatesAndFindsTheContactsOfASphere) {
  MeshWallSettings s;
  s.name = "plate";
  const Mesh m = plane(0.1, 10);
  s.vertices_m = m.v;
  s.triangles = m.t;
  auto g = MeshWallGeometry::create(s, 0.004);
  ASSERT_TRUE(g) << g.error();
  std::array<MeshContactCandidate, 16> out;
  std::vector<std::uint32_t> scratch;
  EXPECT_EQ(g->sphere_contacts({0.05, 0.05, 0.001}, 0.002, out, scratch), 1u);
  EXPECT_NEAR(out[0].distance_m, 0.001, 1e-15);
  EXPECT_EQ(g->sphere_contacts({0.05, 0.05, 0.003}, 0.002, out, scratch), 0u);
  MeshWallSettings bad = s;
  bad.triangles.push_back({0, 1, 99999});
  EXPECT_NE(bad.validate()->find("refers to vertex 99999"), std::string::npos);
  bad = s;
  bad.triangles.push_back({0, 0, 1});
  EXPECT_NE(bad.validate()->find("zero area"), std::string::npos);
  bad = s;
  bad.face_patch = {0};
  EXPECT_TRUE(bad.validate().has_value());
}
