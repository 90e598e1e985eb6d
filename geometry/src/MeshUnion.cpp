#include "MeshUnion.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <limits>

#include "geometry/GeometryError.h"

namespace plowshare::geometry::detail {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<Exact::Point_3>;
using Inexact = CGAL::Exact_predicates_inexact_constructions_kernel;

ExactMesh to_exact(const TriangleMesh& m) {
  std::vector<Exact::Point_3> points;
  points.reserve(m.vertices.size());
  for (const auto& v : m.vertices) points.emplace_back(v.x, v.y, v.z);
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(m.triangles.size());
  for (const auto& t : m.triangles) polygons.push_back({t[0], t[1], t[2]});
  ExactMesh out;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, out);
  return out;
}

struct LabelledTriangles {
  std::vector<Inexact::Triangle_3> triangles;
  std::vector<std::string> labels;
};

using Iterator = std::vector<Inexact::Triangle_3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Inexact, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Inexact, Primitive>>;

}  // namespace

TriangleMesh union_of_solids(const std::vector<TriangleMesh>& parts) {
  if (parts.empty()) return {};
  LabelledTriangles source;
  for (const auto& part : parts) {
    for (std::size_t f = 0; f < part.triangles.size(); ++f) {
      const auto& t = part.triangles[f];
      const auto& a = part.vertices[t[0]];
      const auto& b = part.vertices[t[1]];
      const auto& c = part.vertices[t[2]];
      source.triangles.emplace_back(Inexact::Point_3(a.x, a.y, a.z),
                                    Inexact::Point_3(b.x, b.y, b.z),
                                    Inexact::Point_3(c.x, c.y, c.z));
      source.labels.push_back(part.patch_of(f));
    }
  }

  ExactMesh result = to_exact(parts.front());
  for (std::size_t i = 1; i < parts.size(); ++i) {
    ExactMesh other = to_exact(parts[i]);
    ExactMesh merged;
    if (!PMP::corefine_and_compute_union(result, other, merged)) {
      throw GeometryError("the union of the blade's parts is not a 2-manifold solid (part " +
                          std::to_string(i) + " touches the others along an edge or at a "
                          "point); move it so that the parts overlap or stay apart");
    }
    result = std::move(merged);
  }

  TriangleMesh out;
  std::map<ExactMesh::Vertex_index, std::uint32_t> index;
  for (auto v : result.vertices()) {
    const auto& p = result.point(v);
    index[v] = static_cast<std::uint32_t>(out.vertices.size());
    // Rounded from the exact value: to_double of a lazy number may return its interval's
    // approximation or the exact value's rounding, depending on what was computed before.
    out.vertices.push_back({CGAL::to_double(CGAL::exact(p.x())), CGAL::to_double(CGAL::exact(p.y())),
                            CGAL::to_double(CGAL::exact(p.z()))});
  }
  for (const auto& part : parts) {
    for (const auto& name : part.patch_names) out.patch_index(name);
  }

  Tree tree(source.triangles.begin(), source.triangles.end());
  tree.accelerate_distance_queries();
  for (auto f : result.faces()) {
    std::array<std::uint32_t, 3> tri{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(result.halfedge(f), result)) tri[k++] = index.at(v);
    out.triangles.push_back(tri);
    const Vec3 c = (out.vertices[tri[0]] + out.vertices[tri[1]] + out.vertices[tri[2]]) / 3.0;
    const Inexact::Point_3 query(c.x, c.y, c.z);
    // The closest input face; among faces at (numerically) zero distance the earliest part's.
    const auto closest = tree.closest_point_and_primitive(query);
    const double d_min = std::sqrt(CGAL::squared_distance(query, closest.first));
    std::size_t best = static_cast<std::size_t>(closest.second - source.triangles.begin());
    const double tolerance = std::max(1e-9, 2.0 * d_min);
    std::vector<Primitive::Id> near;
    const Inexact::Iso_cuboid_3 box(query.x() - tolerance, query.y() - tolerance,
                                    query.z() - tolerance, query.x() + tolerance,
                                    query.y() + tolerance, query.z() + tolerance);
    tree.all_intersected_primitives(box, std::back_inserter(near));
    for (auto id : near) {
      const auto candidate = static_cast<std::size_t>(id - source.triangles.begin());
      if (candidate >= best) continue;
      if (std::sqrt(CGAL::squared_distance(query, *id)) <= tolerance) best = candidate;
    }
    out.face_patch.push_back(out.patch_index(source.labels[best]));
  }
  return out;
}

}  // namespace plowshare::geometry::detail
