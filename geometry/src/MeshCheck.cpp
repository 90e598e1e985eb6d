#include "geometry/MeshCheck.h"

#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <map>
#include <numeric>
#include <sstream>

#include "OrientSolid.h"

namespace plowshare::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

std::string at(const Vec3& p) {
  std::ostringstream s;
  s.precision(5);
  s << "(" << p.x << ", " << p.y << ", " << p.z << ") m";
  return s.str();
}

struct EdgeUse {
  int count = 0;
  int forward = 0;  // uses from the lower to the higher vertex index
};

// Faces around each vertex must form one fan; two fans meeting at a vertex make it
// non-manifold even when every edge has two faces.
std::size_t count_non_manifold_vertices(const TriangleMesh& mesh, std::string* first) {
  std::vector<std::vector<std::uint32_t>> faces_of(mesh.vertices.size());
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    for (auto v : mesh.triangles[f]) faces_of[v].push_back(f);
  }
  std::size_t bad = 0;
  for (std::uint32_t v = 0; v < faces_of.size(); ++v) {
    const auto& fs = faces_of[v];
    if (fs.size() < 2) continue;
    std::vector<std::size_t> parent(fs.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    std::map<std::uint32_t, std::size_t> first_face_with_neighbour;
    for (std::size_t i = 0; i < fs.size(); ++i) {
      for (auto w : mesh.triangles[fs[i]]) {
        if (w == v) continue;
        auto [it, added] = first_face_with_neighbour.emplace(w, i);
        if (!added) parent[find(i)] = find(it->second);
      }
    }
    std::size_t roots = 0;
    for (std::size_t i = 0; i < fs.size(); ++i) roots += find(i) == i;
    if (roots > 1) {
      if (bad == 0 && first) *first = at(mesh.vertices[v]);
      ++bad;
    }
  }
  return bad;
}

}  // namespace

MeshCheckReport check_mesh(const TriangleMesh& mesh) {
  MeshCheckReport r;
  // The predicates below need finite coordinates.
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3& x = mesh.vertices[v];
    if (std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z)) continue;
    if (r.non_finite_vertices++ == 0) r.problems.push_back("vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  if (r.non_finite_vertices > 0) return r;
  std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeUse> edges;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    if (repeated || CGAL::collinear(Kernel::Point_3(a.x, a.y, a.z), Kernel::Point_3(b.x, b.y, b.z),
                                    Kernel::Point_3(c.x, c.y, c.z))) {
      if (r.degenerate_faces == 0) r.problems.push_back("degenerate face " + std::to_string(f) + " at " + at(a));
      ++r.degenerate_faces;
    }
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = t[k];
      const std::uint32_t w = t[(k + 1) % 3];
      if (u == w) continue;
      auto& use = edges[{std::min(u, w), std::max(u, w)}];
      ++use.count;
      use.forward += u < w;
    }
  }
  const std::pair<std::uint32_t, std::uint32_t>* first_border = nullptr;
  const std::pair<std::uint32_t, std::uint32_t>* first_nonmanifold = nullptr;
  const std::pair<std::uint32_t, std::uint32_t>* first_flipped = nullptr;
  for (const auto& [e, use] : edges) {
    if (use.count == 1) {
      if (!first_border) first_border = &e;
      ++r.border_edges;
    } else if (use.count > 2) {
      if (!first_nonmanifold) first_nonmanifold = &e;
      ++r.non_manifold_edges;
    } else if (use.forward != 1) {
      if (!first_flipped) first_flipped = &e;
      ++r.inconsistent_edges;
    }
  }
  if (first_border) {
    r.problems.push_back("open: " + std::to_string(r.border_edges) + " border edges, the first from " +
                         at(mesh.vertices[first_border->first]) + " to " +
                         at(mesh.vertices[first_border->second]));
  }
  if (first_nonmanifold) {
    r.problems.push_back("non-manifold: " + std::to_string(r.non_manifold_edges) +
                         " edges with three or more faces, the first at " +
                         at(mesh.vertices[first_nonmanifold->first]));
  }
  std::string vertex_at;
  r.non_manifold_vertices = count_non_manifold_vertices(mesh, &vertex_at);
  if (r.non_manifold_vertices > 0) {
    r.problems.push_back("non-manifold: " + std::to_string(r.non_manifold_vertices) +
                         " vertices where separate fans of faces meet, the first at " + vertex_at);
  }
  if (first_flipped) {
    r.problems.push_back("inconsistent orientation: " + std::to_string(r.inconsistent_edges) +
                         " edges whose two faces disagree, the first at " +
                         at(mesh.vertices[first_flipped->first]));
  }
  r.signed_volume_m3 = detail::signed_volume(mesh);
  if (r.closed() && r.consistently_oriented() && !(r.signed_volume_m3 > 0.0)) {
    r.problems.push_back("inward oriented: the faces' normals point into the solid");
  }

  std::vector<Kernel::Point_3> points;
  for (const auto& v : mesh.vertices) points.emplace_back(v.x, v.y, v.z);
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    polygons.push_back({t[0], t[1], t[2]});
  }
  if (r.two_manifold() && r.consistently_oriented() &&
      PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    Mesh sm;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    PMP::self_intersections(sm, std::back_inserter(pairs));
    r.self_intersections_checked = true;
    r.self_intersecting_pairs = pairs.size();
    if (!pairs.empty()) {
      const auto h = sm.halfedge(pairs.front().first);
      const auto& p = sm.point(sm.target(h));
      r.problems.push_back("self-intersecting: " + std::to_string(pairs.size()) +
                           " pairs of faces cross, the first near " +
                           at({p.x(), p.y(), p.z()}));
    }
    auto component = sm.add_property_map<Mesh::Face_index, std::size_t>("f:component").first;
    r.connected_components = PMP::connected_components(sm, component);
  } else {
    r.problems.push_back("self-intersections not checked: the mesh is not an oriented 2-manifold");
  }
  return r;
}

}  // namespace plowshare::geometry
