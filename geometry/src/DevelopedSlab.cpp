#include "DevelopedSlab.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "OrientSolid.h"
#include "geometry/GeometryError.h"

namespace plowshare::geometry::detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, CGAL::Default, CGAL::Exact_predicates_tag>;

bool inside(const std::vector<Point2>& poly, double u, double v) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto& a = poly[i];
    const auto& b = poly[j];
    if ((a.v > v) != (b.v > v) && u < (b.u - a.u) * (v - a.v) / (b.v - a.v) + a.u) in = !in;
  }
  return in;
}

int classify(const SlabSpec& spec, double u, double v) {
  for (std::size_t p = 0; p < spec.patches.size(); ++p) {
    if (inside(spec.patches[p].outline, u, v)) return static_cast<int>(p);
  }
  return -1;
}

double distance_to_segment(const Point2& p, const Point2& a, const Point2& b) {
  const double du = b.u - a.u, dv = b.v - a.v;
  const double len2 = du * du + dv * dv;
  double t = len2 > 0.0 ? ((p.u - a.u) * du + (p.v - a.v) * dv) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.u - (a.u + t * du), p.v - (a.v + t * dv));
}

// Splits segment a-b into pieces no longer than h on the front surface. The points are
// computed from the lexicographically smaller end, so two patches sharing an edge get
// bit-identical points (the front surface is continuous across it, so its length agrees).
std::vector<Point2> split_segment(Point2 a, Point2 b, double h, const SlabSpec& spec,
                                  std::size_t patch) {
  const bool swapped = std::tie(b.u, b.v) < std::tie(a.u, a.v);
  if (swapped) std::swap(a, b);
  const double len = norm(spec.front(b.u, b.v, patch) - spec.front(a.u, a.v, patch));
  const int pieces = std::max(1, static_cast<int>(std::ceil(len / h - 1e-6)));
  std::vector<Point2> pts;
  for (int i = 0; i <= pieces; ++i) {
    const double t = static_cast<double>(i) / pieces;
    pts.push_back(i == pieces ? b : Point2{a.u + t * (b.u - a.u), a.v + t * (b.v - a.v)});
  }
  if (swapped) std::reverse(pts.begin(), pts.end());
  return pts;
}

}  // namespace

TriangleMesh build_developed_slab(const SlabSpec& spec) {
  // Our own point placement instead of Delaunay refinement: borders are split evenly (exactly
  // reproducible, so shared borders match) and the inside gets a hexagonal lattice kept clear
  // of every border. Refinement with rounded midpoints turns borders into zigzags with flat
  // faces along them; with exact midpoints it is far too slow.
  const double h = spec.max_edge_m;
  const double clearance = 0.45 * h;
  Cdt cdt;
  std::vector<std::pair<Point2, Point2>> borders;
  // Split points of different borders can land 1e-18 m apart (0.01 and 0.010000000000000002);
  // such twins are snapped to the first one seen.
  std::vector<Point2> placed;
  const double snap = 1e-9 * h;
  auto snapped = [&](const Point2& q) {
    for (const auto& r : placed) {
      if (std::abs(r.u - q.u) <= snap && std::abs(r.v - q.v) <= snap) return r;
    }
    placed.push_back(q);
    return q;
  };
  for (std::size_t pi = 0; pi < spec.patches.size(); ++pi) {
    const auto& o = spec.patches[pi].outline;
    for (std::size_t i = 0; i < o.size(); ++i) {
      const auto& a = o[i];
      const auto& b = o[(i + 1) % o.size()];
      if (a.u == b.u && a.v == b.v) continue;
      borders.emplace_back(a, b);
      auto pts = split_segment(a, b, h, spec, pi);
      for (auto& q : pts) q = snapped(q);
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        cdt.insert_constraint(Kernel::Point_2(pts[k].u, pts[k].v),
                              Kernel::Point_2(pts[k + 1].u, pts[k + 1].v));
      }
    }
  }
  // One hexagonal lattice per patch, finer where the surface is steep, offset by odd fractions
  // so that its points do not line up with borders or other parts' planes at round numbers,
  // and kept clear of every border in the patch's own stretched metric.
  for (std::size_t pi = 0; pi < spec.patches.size(); ++pi) {
    const SlabPatch& patch = spec.patches[pi];
    const double du = h / patch.u_stretch, dv = h * std::sqrt(3.0) / 2.0 / patch.v_stretch;
    double lo_u = 1e300, hi_u = -1e300, lo_v = 1e300, hi_v = -1e300;
    for (const auto& q : patch.outline) {
      lo_u = std::min(lo_u, q.u);
      hi_u = std::max(hi_u, q.u);
      lo_v = std::min(lo_v, q.v);
      hi_v = std::max(hi_v, q.v);
    }
    auto stretched = [&](const Point2& q) { return Point2{q.u * patch.u_stretch, q.v * patch.v_stretch}; };
    for (int row = 0; lo_v + (row + 0.3137) * dv < hi_v; ++row) {
      const double v = lo_v + (row + 0.3137) * dv;
      const double shift = (row % 2 ? 0.5 : 0.0) + 0.2718;
      for (int col = 0; lo_u + (col + shift) * du < hi_u; ++col) {
        const Point2 p{lo_u + (col + shift) * du, v};
        if (classify(spec, p.u, p.v) != static_cast<int>(pi)) continue;
        bool clear = true;
        for (const auto& [a, b] : borders) {
          if (distance_to_segment(stretched(p), stretched(a), stretched(b)) < clearance) {
            clear = false;
            break;
          }
        }
        if (clear) cdt.insert(Kernel::Point_2(p.u, p.v));
      }
    }
  }

  // Borders split in floating point are zigzags of ~1e-17 m amplitude, and the triangulation
  // fills them with flat faces. A flat face is dropped; when the face across its long edge is
  // in the domain, that face is split at the flat face's middle vertex instead, so the border
  // keeps every vertex and no hole or pinch appears.
  const double flat_area = 1e-12 * h * h;
  std::map<Cdt::Face_handle, int> face_patch;
  std::vector<Cdt::Face_handle> flat;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const auto& p0 = f->vertex(0)->point();
    const auto& p1 = f->vertex(1)->point();
    const auto& p2 = f->vertex(2)->point();
    const double area = 0.5 * std::abs((p1.x() - p0.x()) * (p2.y() - p0.y()) -
                                       (p2.x() - p0.x()) * (p1.y() - p0.y()));
    const auto c = CGAL::centroid(p0, p1, p2);
    if (area < flat_area) {
      face_patch[f] = -1;
      flat.push_back(f);
    } else {
      face_patch[f] = classify(spec, c.x(), c.y());
    }
  }
  struct Face2 {
    std::array<Cdt::Vertex_handle, 3> v;  // counter-clockwise
    int patch;
  };
  std::map<Cdt::Face_handle, std::vector<Face2>> replaced;
  for (auto f : flat) {
    int longest = 0;
    double longest_len = -1.0;
    for (int k = 0; k < 3; ++k) {
      const double len = CGAL::squared_distance(f->vertex(Cdt::ccw(k))->point(),
                                                f->vertex(Cdt::cw(k))->point());
      if (len > longest_len) {
        longest_len = len;
        longest = k;
      }
    }
    auto g = f->neighbor(longest);
    if (cdt.is_infinite(g) || face_patch.at(g) < 0 || replaced.count(g)) continue;
    const int j = g->index(f);
    auto q = g->vertex(j), e1 = g->vertex(Cdt::ccw(j)), e2 = g->vertex(Cdt::cw(j));
    auto m = f->vertex(longest);
    replaced[g] = {{{q, e1, m}, face_patch.at(g)}, {{q, m, e2}, face_patch.at(g)}};
  }
  std::vector<Face2> domain;
  for (const auto& [f, p] : face_patch) {
    if (p < 0) continue;
    auto it = replaced.find(f);
    if (it != replaced.end()) {
      domain.insert(domain.end(), it->second.begin(), it->second.end());
    } else {
      domain.push_back({{f->vertex(0), f->vertex(1), f->vertex(2)}, p});
    }
  }

  std::map<Cdt::Vertex_handle, std::uint32_t> index;
  std::vector<Cdt::Vertex_handle> handles;
  std::vector<std::size_t> vertex_patch;
  std::vector<double> vertex_offset_norm;
  std::vector<Vec3> vertex_offset;
  struct IndexedFace {
    std::array<std::uint32_t, 3> v;
    int patch;
  };
  std::vector<IndexedFace> faces;
  for (const auto& face2 : domain) {
    IndexedFace face{{}, face2.patch};
    const Vec3& offset = spec.patches[static_cast<std::size_t>(face2.patch)].back_offset;
    for (int k = 0; k < 3; ++k) {
      auto vh = face2.v[k];
      auto [it, added] = index.emplace(vh, static_cast<std::uint32_t>(handles.size()));
      if (added) {
        handles.push_back(vh);
        vertex_patch.push_back(static_cast<std::size_t>(face2.patch));
        vertex_offset.push_back(offset);
        vertex_offset_norm.push_back(norm(offset));
      } else if (norm(offset) > vertex_offset_norm[it->second]) {
        // A vertex shared by patches gets the thickest patch's offset: no patch is thinner
        // than asked for.
        vertex_offset_norm[it->second] = norm(offset);
        vertex_offset[it->second] = offset;
      }
      face.v[k] = it->second;
    }
    faces.push_back(face);
  }
  if (faces.empty()) throw GeometryError("slab outline encloses no area");

  // Thickness blends from a thick patch into its neighbours at one metre of offset per metre
  // of distance instead of jumping within one ring of triangles: a jump of centimetres (a
  // steep lobe next to a wing) makes back faces whose chords cut through the side walls once
  // the slab is bent onto the drum. The blend is a fillet on the back; fronts are unchanged.
  for (std::uint32_t i = 0; i < handles.size(); ++i) {
    const Point2 q{handles[i]->point().x(), handles[i]->point().y()};
    for (const auto& patch : spec.patches) {
      const double t = norm(patch.back_offset);
      if (t <= vertex_offset_norm[i]) continue;
      double d = inside(patch.outline, q.u, q.v) ? 0.0 : 1e300;
      for (std::size_t k = 0; k < patch.outline.size() && d > 0.0; ++k) {
        d = std::min(d, distance_to_segment(q, patch.outline[k], patch.outline[(k + 1) % patch.outline.size()]));
      }
      const double blended = t - d;
      if (blended > vertex_offset_norm[i]) {
        vertex_offset[i] = patch.back_offset * (blended / t);
        vertex_offset_norm[i] = blended;
      }
    }
  }

  TriangleMesh mesh;
  const auto n = static_cast<std::uint32_t>(handles.size());
  mesh.vertices.resize(2 * n);
  std::vector<Vec3> developed_front(n);
  double thickest = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto& pt = handles[i]->point();
    developed_front[i] = spec.front(pt.x(), pt.y(), vertex_patch[i]);
    mesh.vertices[i] = spec.to_world(developed_front[i]);
    mesh.vertices[n + i] = spec.to_world(developed_front[i] + vertex_offset[i]);
    thickest = std::max(thickest, vertex_offset_norm[i]);
  }
  // Side walls of thick (steep) patches are split into layers no longer than a cell, so that
  // their chords follow the curved map as closely as the faces do.
  const int layers = std::max(1, static_cast<int>(std::ceil(thickest / h - 1e-9)));
  std::map<std::uint32_t, std::vector<std::uint32_t>> wall_column;  // border vertex -> layers
  auto column = [&](std::uint32_t v) -> const std::vector<std::uint32_t>& {
    auto [it, added] = wall_column.try_emplace(v);
    if (added) {
      it->second.push_back(v);
      for (int k = 1; k < layers; ++k) {
        it->second.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
        mesh.vertices.push_back(spec.to_world(developed_front[v] + vertex_offset[v] * (double(k) / layers)));
      }
      it->second.push_back(v + n);
    }
    return it->second;
  };
  const auto back = mesh.patch_index(spec.back_label);
  const auto edge = mesh.patch_index(spec.edge_label);
  std::vector<std::uint16_t> front_ids;
  for (const auto& p : spec.patches) front_ids.push_back(mesh.patch_index(p.front_label));
  for (const auto& f : faces) {
    mesh.triangles.push_back(f.v);
    mesh.face_patch.push_back(front_ids[static_cast<std::size_t>(f.patch)]);
    mesh.triangles.push_back({f.v[0] + n, f.v[2] + n, f.v[1] + n});
    mesh.face_patch.push_back(back);
  }
  // Border edges: directed edges of domain faces whose reverse no domain face has.
  std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
  for (const auto& f : faces) {
    for (int k = 0; k < 3; ++k) directed.insert({f.v[k], f.v[(k + 1) % 3]});
  }
  std::map<std::uint32_t, int> border_degree;
  for (const auto& [a, b] : directed) {
    if (directed.count({b, a})) continue;
    ++border_degree[a];
    ++border_degree[b];
    const auto ca = column(a);
    const auto cb = column(b);
    for (int k = 0; k < layers; ++k) {
      mesh.triangles.push_back({cb[k], ca[k], ca[k + 1]});
      mesh.face_patch.push_back(edge);
      mesh.triangles.push_back({cb[k], ca[k + 1], cb[k + 1]});
      mesh.face_patch.push_back(edge);
    }
  }
  for (const auto& [v, degree] : border_degree) {
    if (degree != 2) {
      const auto& pt = handles[v]->point();
      throw GeometryError("the blade outline pinches at developed point (" +
                          std::to_string(pt.x()) + ", " + std::to_string(pt.y()) +
                          ") m: patches touch at a single point; change the lobe or rear "
                          "surface parameters so that they overlap or stay apart");
    }
  }
  orient_outward(mesh);
  return mesh;
}

}  // namespace plowshare::geometry::detail
