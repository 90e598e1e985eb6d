#include "geometry/CanonicalMesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

namespace plowshare::geometry {
namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;  // directed
using Triangle = std::array<std::uint32_t, 3>;

// Coplanar within rounding of an exact construction to doubles (distance over size).
constexpr double kFlatSine = 1e-9;
// Vertices are snapped to multiples of 2^-40 m; flatness allows for that much movement.
constexpr double kSnap_m = 0x1p-40;

// A fixed pseudo-random weight per vertex rank: the perturbation that makes the Delaunay
// triangulation of cocircular points unique (a regular triangulation with infinitesimal
// weights; ranks themselves would be affine on a grid and decide nothing).
double tie_weight(std::uint32_t rank) {
  std::uint64_t h = (std::uint64_t(rank) + 1) * 0x9E3779B97F4A7C15ull;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 29;
  return double(h >> 11) * (1.0 / 9007199254740992.0);
}

bool prefers_odd_diagonal_from_smallest(const TriangleMesh& m, const std::array<std::uint32_t, 4>& q);

// Which diagonal of the flat convex quad q (counter-clockwise about its normal) is Delaunay:
// true for q[1]-q[3], false for q[0]-q[2]. Computed from the quad alone, started at its
// smallest vertex, so that the answer does not depend on the diagonal the mesh has now (a
// flip and its reverse can never both be taken).
bool prefers_odd_diagonal(const TriangleMesh& m, std::array<std::uint32_t, 4> q) {
  const auto first = std::min_element(q.begin(), q.end());
  // Started one vertex on, the even and odd diagonals trade places.
  const bool swapped = (first - q.begin()) % 2 == 1;
  std::rotate(q.begin(), first, q.end());
  return prefers_odd_diagonal_from_smallest(m, q) != swapped;
}

bool prefers_odd_diagonal_from_smallest(const TriangleMesh& m, const std::array<std::uint32_t, 4>& q) {
  Vec3 n{};
  for (int k = 0; k < 4; ++k) n += cross(m.vertices[q[k]], m.vertices[q[(k + 1) % 4]]);
  n = normalized(n);
  const Vec3 seed = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized(cross(n, seed));
  const Vec3 v = cross(n, u);
  const Vec3 o = m.vertices[q[3]];
  std::array<std::array<double, 4>, 3> rows{};  // x, y, x^2 + y^2, weight; relative to q[3]
  const double w3 = tie_weight(q[3]);
  for (int k = 0; k < 3; ++k) {
    const Vec3 d = m.vertices[q[k]] - o;
    const double x = dot(d, u), y = dot(d, v);
    rows[k] = {x, y, x * x + y * y, tie_weight(q[k]) - w3};
  }
  auto det3 = [&](int col) {
    const auto &a = rows[0], &b = rows[1], &c = rows[2];
    return a[0] * (b[1] * c[col] - b[col] * c[1]) - a[1] * (b[0] * c[col] - b[col] * c[0]) +
           a[col] * (b[0] * c[1] - b[1] * c[0]);
  };
  // > 0: q[3] lies inside the circle through q[0], q[1], q[2], so q[0]-q[2] is not Delaunay.
  const double incircle = det3(2);
  double scale = 0.0;
  for (const auto& r : rows) scale = std::max(scale, r[2]);
  const double tolerance = 1e-9 * scale * scale;
  if (std::abs(incircle) > tolerance) return incircle > 0.0;
  // Cocircular: lift by the weights instead of the squared distance.
  return det3(3) > 0.0;
}

}  // namespace

TriangleMesh canonical_mesh(const TriangleMesh& in) {
  // Vertices in coordinate order; the rank is the new index.
  // Snapped to a grid of 2^-40 m (about a picometre): the same point constructed along
  // another path of the union can differ in its last bits.
  std::vector<Vec3> snapped(in.vertices.size());
  for (std::size_t i = 0; i < snapped.size(); ++i) {
    const Vec3& p = in.vertices[i];
    snapped[i] = {std::ldexp(std::nearbyint(std::ldexp(p.x, 40)), -40), std::ldexp(std::nearbyint(std::ldexp(p.y, 40)), -40),
                  std::ldexp(std::nearbyint(std::ldexp(p.z, 40)), -40)};
  }
  std::vector<std::uint32_t> order(in.vertices.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
    const Vec3 &a = snapped[i], &b = snapped[j];
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  });
  std::vector<std::uint32_t> rank(in.vertices.size());
  TriangleMesh m;
  m.patch_names = in.patch_names;
  m.vertices.reserve(in.vertices.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    rank[order[k]] = k;
    m.vertices.push_back(snapped[order[k]]);
  }
  m.triangles.reserve(in.triangles.size());
  for (const auto& t : in.triangles) m.triangles.push_back({rank[t[0]], rank[t[1]], rank[t[2]]});
  m.face_patch = in.face_patch;

  std::map<Edge, std::uint32_t> face_of;
  auto link = [&](std::uint32_t f, bool add) {
    const Triangle& t = m.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const Edge e{t[k], t[(k + 1) % 3]};
      if (add)
        face_of[e] = f;
      else
        face_of.erase(e);
    }
  };
  for (std::uint32_t f = 0; f < m.triangles.size(); ++f) link(f, true);
  auto third = [&](const Triangle& t, std::uint32_t a, std::uint32_t b) {
    for (auto v : t)
      if (v != a && v != b) return v;
    return t[0];
  };

  // Lawson flips inside flat regions until none applies (bounded: a flip sequence of a
  // regular triangulation terminates; the bound only guards against a damaged input).
  const std::size_t max_passes = 1000;
  for (std::size_t pass = 0; pass < max_passes; ++pass) {
    std::vector<Edge> edges;
    for (const auto& [e, f] : face_of)
      if (e.first < e.second) edges.push_back(e);
    bool flipped = false;
    for (const auto& [a, b] : edges) {
      const auto f1_at = face_of.find({a, b});
      const auto f2_at = face_of.find({b, a});
      if (f1_at == face_of.end() || f2_at == face_of.end()) continue;
      const std::uint32_t f1 = f1_at->second, f2 = f2_at->second;
      if (m.is_labelled() && m.face_patch[f1] != m.face_patch[f2]) continue;
      const std::uint32_t c = third(m.triangles[f1], a, b);  // f1 = (a, b, c)
      const std::uint32_t d = third(m.triangles[f2], a, b);  // f2 = (b, a, d)
      if (c == d || face_of.count({c, d}) || face_of.count({d, c})) continue;
      // Flat: all four corners within rounding of the quad's plane (the Newell normal stays
      // well defined when one of the two triangles is a sliver).
      const Vec3 &pa = m.vertices[a], &pb = m.vertices[b], &pc = m.vertices[c], &pd = m.vertices[d];
      const Vec3 newell = cross(pa, pd) + cross(pd, pb) + cross(pb, pc) + cross(pc, pa);
      const double span = std::max({norm(pb - pa), norm(pc - pa), norm(pd - pa), norm(pc - pd)});
      if (!(norm(newell) > 1e-12 * span * span)) continue;
      const Vec3 n = newell / norm(newell);
      const Vec3 centre = (pa + pb + pc + pd) / 4.0;
      bool flat = true;
      for (const Vec3* q : {&pa, &pb, &pc, &pd}) flat = flat && std::abs(dot(*q - centre, n)) <= kFlatSine * span + 2.0 * kSnap_m;
      if (!flat) continue;
      // The other diagonal must leave two proper triangles facing the same way.
      const double min_area2 = 0.0;
      if (dot(cross(pd - pa, pc - pa), n) <= min_area2 || dot(cross(pb - pd, pc - pd), n) <= min_area2) continue;
      // Quad a, d, b, c counter-clockwise: diagonal a-b is the even one.
      if (!prefers_odd_diagonal(m, {a, d, b, c})) continue;
      link(f1, false);
      link(f2, false);
      m.triangles[f1] = {a, d, c};
      m.triangles[f2] = {d, b, c};
      link(f1, true);
      link(f2, true);
      flipped = true;
    }
    if (!flipped) break;
  }

  // Each triangle from its smallest vertex (orientation kept), then the list sorted.
  for (auto& t : m.triangles) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::vector<std::uint32_t> faces(m.triangles.size());
  std::iota(faces.begin(), faces.end(), 0u);
  std::sort(faces.begin(), faces.end(), [&](std::uint32_t i, std::uint32_t j) { return m.triangles[i] < m.triangles[j]; });
  TriangleMesh out;
  out.vertices = std::move(m.vertices);
  out.patch_names = m.patch_names;
  out.triangles.reserve(faces.size());
  for (auto f : faces) {
    out.triangles.push_back(m.triangles[f]);
    if (m.is_labelled()) out.face_patch.push_back(m.face_patch[f]);
  }
  return out;
}

}  // namespace plowshare::geometry
