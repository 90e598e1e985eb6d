#include "dem/WallFace.h"

#include <cmath>

namespace plowshare::dem {
namespace {

Vec3 unit(const Vec3& v) { return v * (1.0 / norm(v)); }

WallFace plane_face(std::uint32_t wall, const Vec3& point, const Vec3& inward) {
  WallFace f;
  f.kind = FaceKind::plane;
  f.wall = wall;
  f.point_m = point;
  f.direction = unit(inward);
  return f;
}

}  // namespace

bool face_distance(const WallFace& f, const Vec3& p, FaceDistance& out) {
  switch (f.kind) {
    case FaceKind::plane: {
      if (f.radius_m > 0.0) {
        // A cylinder cap: only the disc inside the cylinder exists.
        const Vec3 d = p - f.axis_point_m;
        const Vec3 perp = d - dot(d, f.axis_direction) * f.axis_direction;
        if (norm2(perp) > f.radius_m * f.radius_m) return false;
      }
      out.distance_m = dot(p - f.point_m, f.direction);
      out.toward_wall = -f.direction;
      return true;
    }
    case FaceKind::cylinder_inner: {
      const Vec3 d = p - f.point_m;
      const double axial = dot(d, f.direction);
      if (axial < 0.0 || axial > f.length_m) return false;
      const Vec3 perp = d - axial * f.direction;
      const double rho = norm(perp);
      if (rho < 1e-12 * f.radius_m) return false;
      out.distance_m = f.radius_m - rho;
      out.toward_wall = perp * (1.0 / rho);
      return true;
    }
  }
  return false;
}

bool face_within_reach(const WallFace& f, const Vec3& p, double reach) {
  switch (f.kind) {
    case FaceKind::plane: return std::fabs(dot(p - f.point_m, f.direction)) < reach;
    case FaceKind::cylinder_inner: {
      const Vec3 d = p - f.point_m;
      const double rho = norm(d - dot(d, f.direction) * f.direction);
      return std::fabs(f.radius_m - rho) < reach;
    }
  }
  return true;
}

std::vector<WallFace> make_faces(const WallSettings& w, std::uint32_t index) {
  std::vector<WallFace> faces;
  switch (w.shape) {
    case WallShape::plane: faces.push_back(plane_face(index, w.point_m, w.normal)); break;
    case WallShape::box: {
      const Vec3 lo = w.min_m;
      const Vec3 hi = w.max_m;
      const Vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      for (int k = 0; k < 6; ++k)
        if (!w.open_faces[k]) faces.push_back(plane_face(index, k % 2 == 0 ? lo : hi, normals[k]));
      break;
    }
    case WallShape::cylinder: {
      const Vec3 u = unit(w.axis_direction);
      WallFace side;
      side.kind = FaceKind::cylinder_inner;
      side.wall = index;
      side.point_m = w.axis_start_m;
      side.direction = u;
      side.radius_m = w.radius_m;
      side.length_m = w.length_m;
      faces.push_back(side);
      auto cap = [&](const Vec3& point, const Vec3& inward) {
        WallFace f = plane_face(index, point, inward);
        f.radius_m = w.radius_m;
        f.axis_point_m = w.axis_start_m;
        f.axis_direction = u;
        faces.push_back(f);
      };
      if (w.cap_start) cap(w.axis_start_m, u);
      if (w.cap_end) cap(w.axis_start_m + w.length_m * u, -u);
      break;
    }
  }
  return faces;
}

ErrorText WallSettings::validate() const {
  const std::string who = "wall '" + name + "': ";
  switch (shape) {
    case WallShape::plane:
      if (!(norm(normal) > 0.0)) return who + "plane normal must be non-zero";
      break;
    case WallShape::box:
      if (!(max_m.x > min_m.x && max_m.y > min_m.y && max_m.z > min_m.z))
        return who + "box max must exceed min on every axis";
      break;
    case WallShape::cylinder:
      if (!(norm(axis_direction) > 0.0)) return who + "cylinder axis must be non-zero";
      if (!(radius_m > 0.0)) return who + "cylinder radius must be > 0";
      if (!(length_m > 0.0)) return who + "cylinder length must be > 0";
      break;
  }
  if (rotation)
    if (auto e = rotation->validate()) return who + *e;
  return std::nullopt;
}

}  // namespace plowshare::dem
