#pragma once
// Rigid clumps of spheres. The member spheres live in ParticleStore as ordinary spheres that
// carry their body's index, so the neighbour list, the walls, the meshes and the contact kernel
// see only spheres; this store holds the rigid bodies themselves, one array per field, in
// insertion order (bodies are never re-sorted, only their members are).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/Quaternion.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

// One clump as the user gives it: a template of SimulationSettings::clump_templates placed with
// its centre of mass at position_m and its principal frame turned by `orientation`.
struct ClumpSpec {
  unsigned template_index = 0;
  Vec3 position_m;          // centre of mass
  Quaternion orientation;   // principal (template) frame to world; normalised on insertion
  Vec3 velocity_m_s;        // of the centre of mass
  Vec3 omega_rad_s;         // world frame
  unsigned material = 0;
  unsigned family = 0;
};

struct BodyStore {
  std::vector<Vec3> position;           // centre of mass (m)
  std::vector<Vec3> velocity;           // (m/s)
  std::vector<Quaternion> orientation;  // principal frame to world, unit
  // Angular momentum in the principal frame (kg m^2/s): what the free-rotation splitting
  // integrates; the world angular momentum is orientation.rotate(body_momentum).
  std::vector<Vec3> body_momentum;
  std::vector<Vec3> principal_inertia;  // (kg m^2), diagonal in the principal frame
  std::vector<Vec3> force;              // reduced from the members, last evaluation (N)
  std::vector<Vec3> torque;             // about the centre of mass, world frame (N m)
  std::vector<double> mass;
  std::vector<double> inv_mass;
  std::vector<std::uint32_t> template_index;
  std::vector<std::uint32_t> material;
  std::vector<std::uint32_t> family;
  // Members are the particles with ids first_member_id .. first_member_id + member_count - 1,
  // in the template's member order.
  std::vector<std::uint32_t> first_member_id;
  std::vector<std::uint32_t> member_count;

  std::size_t size() const { return position.size(); }
  Vec3 omega(std::size_t b) const {
    const Vec3 pi = body_momentum[b], inertia = principal_inertia[b];
    return orientation[b].rotate({pi.x / inertia.x, pi.y / inertia.y, pi.z / inertia.z});
  }
  Vec3 angular_momentum(std::size_t b) const { return orientation[b].rotate(body_momentum[b]); }
  std::size_t memory_bytes() const {
    return position.capacity() * (6 * sizeof(Vec3) + sizeof(Quaternion) + 2 * sizeof(double) +
                                  5 * sizeof(std::uint32_t));
  }
};

}  // namespace plowshare::dem
