#include "MeshRepair.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <numeric>
#include <tuple>
#include <unordered_map>

#include "geometry/GeometryError.h"
#include "geometry/MeshCheck.h"

namespace plowshare::geometry::detail {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

struct CellKey {
  long long x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    return std::hash<long long>()(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
  }
};

// Merges vertices within tol of each other (cells of size tol, neighbours searched), keeping
// the one with the smallest coordinates: the result depends on the points, not on the order
// they come in (CGAL's union lists them in an order that follows memory addresses).
std::vector<std::uint32_t> merge_close_vertices(const std::vector<Vec3>& in, double tol,
                                                std::vector<Vec3>& out) {
  std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> grid;
  std::vector<std::uint32_t> remap(in.size());
  auto key = [&](const Vec3& p) {
    return CellKey{static_cast<long long>(std::floor(p.x / tol)),
                   static_cast<long long>(std::floor(p.y / tol)),
                   static_cast<long long>(std::floor(p.z / tol))};
  };
  std::vector<std::uint32_t> order(in.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::tie(in[a].x, in[a].y, in[a].z) < std::tie(in[b].x, in[b].y, in[b].z);
  });
  for (const std::uint32_t i : order) {
    const CellKey k = key(in[i]);
    std::int64_t found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx)
      for (long long dy = -1; dy <= 1 && found < 0; ++dy)
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == grid.end()) continue;
          for (auto j : it->second) {
            if (norm(out[j] - in[i]) <= tol) {
              found = j;
              break;
            }
          }
        }
    if (found < 0) {
      found = static_cast<std::int64_t>(out.size());
      out.push_back(in[i]);
      grid[k].push_back(static_cast<std::uint32_t>(found));
    }
    remap[i] = static_cast<std::uint32_t>(found);
  }
  return remap;
}

std::string at(const Kernel::Point_3& p) {
  std::ostringstream s;
  s.precision(5);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return s.str();
}

}  // namespace

TriangleMesh repair_triangle_soup(const TriangleMesh& soup, const std::string& source,
                                  std::vector<std::string>& repairs) {
  if (soup.triangles.empty()) throw GeometryError(source + ": the file holds no triangles");
  Vec3 lo = soup.vertices.front(), hi = lo;
  for (const auto& v : soup.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  // STL stores float32: points meant to coincide can differ by ~1e-7 of the model size.
  const double tol = std::max(1e-12, 1e-7 * norm(hi - lo));
  std::vector<Vec3> merged;
  const auto remap = merge_close_vertices(soup.vertices, tol, merged);
  const std::size_t unused = soup.vertices.size() - merged.size();
  if (unused > 0) repairs.push_back("merged " + std::to_string(unused) + " duplicate vertices");

  std::vector<std::vector<std::size_t>> polygons;
  std::vector<std::uint16_t> labels;
  std::set<std::array<std::uint32_t, 3>> seen;
  std::size_t degenerate = 0, duplicate = 0;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    std::array<std::uint32_t, 3> t{remap[soup.triangles[f][0]], remap[soup.triangles[f][1]],
                                   remap[soup.triangles[f][2]]};
    const auto& a = merged[t[0]];
    const auto& b = merged[t[1]];
    const auto& c = merged[t[2]];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
        CGAL::collinear(Kernel::Point_3(a.x, a.y, a.z), Kernel::Point_3(b.x, b.y, b.z),
                        Kernel::Point_3(c.x, c.y, c.z))) {
      ++degenerate;
      continue;
    }
    auto sorted = t;
    std::sort(sorted.begin(), sorted.end());
    if (!seen.insert(sorted).second) {
      ++duplicate;
      continue;
    }
    polygons.push_back({t[0], t[1], t[2]});
    labels.push_back(soup.is_labelled() ? soup.face_patch[f] : 0);
  }
  if (degenerate) repairs.push_back("dropped " + std::to_string(degenerate) + " degenerate faces");
  if (duplicate) repairs.push_back("dropped " + std::to_string(duplicate) + " duplicate faces");

  std::vector<Kernel::Point_3> points;
  for (const auto& v : merged) points.emplace_back(v.x, v.y, v.z);
  const std::size_t points_before = points.size();
  const bool orientable = PMP::orient_polygon_soup(points, polygons);
  if (!orientable || points.size() != points_before) {
    throw GeometryError(source + ": non-manifold: " +
                        std::to_string(points.size() - points_before) +
                        " vertices or edges are shared by separate sheets of faces, so the "
                        "surface cannot be oriented as one solid");
  }
  Mesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  const std::size_t stitched = PMP::stitch_borders(sm);
  if (stitched) repairs.push_back("stitched " + std::to_string(stitched) + " border edge pairs");
  sm.collect_garbage();
  std::size_t border = 0;
  Mesh::Halfedge_index first_border;
  for (auto h : sm.halfedges()) {
    if (sm.is_border(h)) {
      if (border == 0) first_border = h;
      ++border;
    }
  }
  if (border > 0) {
    throw GeometryError(source + ": open: " + std::to_string(border) +
                        " border edges remain after merging and stitching, the first from " +
                        at(sm.point(sm.source(first_border))) + " to " +
                        at(sm.point(sm.target(first_border))) +
                        "; the surface must be closed to bound a solid");
  }
  const bool was_outward = PMP::is_outward_oriented(sm);
  PMP::orient_to_bound_a_volume(sm);
  if (!was_outward) repairs.push_back("reoriented faces to point outward");

  TriangleMesh out;
  out.patch_names = soup.patch_names;
  std::map<Mesh::Vertex_index, std::uint32_t> index;
  for (auto v : sm.vertices()) {
    index[v] = static_cast<std::uint32_t>(out.vertices.size());
    const auto& p = sm.point(v);
    out.vertices.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : sm.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[k++] = index.at(v);
    out.triangles.push_back(t);
    if (soup.is_labelled()) out.face_patch.push_back(labels.at(static_cast<std::size_t>(f)));
  }
  return out;
}

}  // namespace plowshare::geometry::detail
