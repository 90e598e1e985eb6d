#pragma once
// A wall made of a triangle mesh (the plain arrays geometry/ produces, passed on by design/),
// with its patch labels, its material and an optional prescribed rotation. MeshWallGeometry is
// the set-up-time part the contact loop needs: the broad-phase grid and the topology for the
// one-contact rule, both in the mesh's rest frame.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dem/MeshContactFilter.h"
#include "dem/Result.h"
#include "dem/RigidMotion.h"
#include "dem/RotationProfile.h"
#include "dem/TriangleGrid.h"
#include "dem/TriangleMeshTopology.h"

namespace plowshare::dem {

struct MeshWallSettings {
  std::string name;
  std::vector<Vec3> vertices_m;  // rest frame (angle 0)
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint16_t> face_patch;  // optional, one per triangle
  std::vector<std::string> patch_names;
  unsigned material = 0;
  // Prescribed motion: either the closed-form `rotation` (kept as it was, evaluated exactly at
  // every step) or the general phase list `motion` (RigidMotion: rotations, translations,
  // composed phases, a servo), not both.
  std::optional<RotationProfile> rotation;
  std::vector<MotionPhase> motion;
  // Torque about this point; replaced by the rotation origin (or the first rotation phase's
  // axis point) when the mesh turns, so the axial component is the torque about the axis.
  Vec3 torque_reference_m;

  bool moves() const { return rotation.has_value() || !motion.empty(); }

  // Indices in range, finite coordinates, no zero-area triangle, labels consistent.
  ErrorText validate() const;
};

class MeshWallGeometry {
 public:
  // cell_size_m: broad-phase cell, about the largest particle diameter.
  static Result<MeshWallGeometry> create(const MeshWallSettings& settings, double cell_size_m);

  // Contacts of a sphere whose centre is given in the mesh's rest frame: every triangle within
  // reach, filtered to one contact per touched surface region. Writes at most out.size()
  // contacts and returns how many the sphere has (more than out.size() means some were lost,
  // which the caller reports). `scratch` is reused between calls.
  std::size_t sphere_contacts(const Vec3& centre_rest, double radius_m,
                              std::span<MeshContactCandidate> out,
                              std::vector<std::uint32_t>& scratch) const;

  // Whether some triangle lies within radius_m of a centre given in the rest frame (closest
  // points, as sphere_contacts measures them). A sphere for which this is false at radius r + a
  // cannot touch the mesh while its centre stays within a of that point in the rest frame.
  bool within_reach(const Vec3& centre_rest, double radius_m) const;

  // A ball in the rest frame that holds every triangle: a sphere farther than its radius plus
  // the sphere's from its centre cannot touch the mesh.
  const Vec3& bounding_centre_m() const { return bounding_centre_m_; }
  double bounding_radius_m() const { return bounding_radius_m_; }

  std::size_t triangle_count() const { return triangles_.size(); }
  const Vec3& vertex(std::uint32_t v) const { return vertices_[v]; }
  const std::array<std::uint32_t, 3>& triangle(std::uint32_t t) const { return triangles_[t]; }

 private:
  std::vector<Vec3> vertices_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  TriangleGrid grid_;
  TriangleMeshTopology topology_;
  Vec3 bounding_centre_m_;
  double bounding_radius_m_ = 0.0;
};

}  // namespace plowshare::dem
