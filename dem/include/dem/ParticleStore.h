#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/ContactGeometry.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

// A sphere touches at most three faces of convex analytic walls at once (a box corner); a
// fourth simultaneous wall contact is computed without history and counted.
inline constexpr int kWallSlots = 3;

// One cache line each (the vector's storage is aligned with the type): unaligned, every slot
// straddled two lines, and the first load from a touching wall's slot was the wall routine's
// hottest spot in a profile of the box bench.
struct alignas(64) WallContactSlot {
  std::int32_t face = -1;  // global wall face index, -1 when free
  ContactState state;
};
// Checkpoints write the slots as raw bytes: the alignment must not change their size.
static_assert(sizeof(WallContactSlot) == 64);

// A sphere can touch a mesh wall in several places (a concave corner of a blade); each contact
// keeps its history in a slot matched, step to step, by the nearest contact point in the mesh's
// rest frame, so that the history survives crossing from one triangle to the next.
inline constexpr int kMeshSlots = 4;

struct MeshContactSlot {
  std::int32_t mesh = -1;  // mesh wall index, -1 when free
  Vec3 point_rest_m;       // last contact point, in the mesh's rest frame
  ContactState state;
};

// One sphere as the user gives it; the store derives mass and inertia from the material.
struct ParticleSpec {
  Vec3 position_m;
  Vec3 velocity_m_s;
  Vec3 omega_rad_s;
  double radius_m = 0.0;
  unsigned material = 0;
  unsigned family = 0;  // group tag for output and insertion bookkeeping
};

// Structure of arrays: one array per field, in cell order after every neighbour rebuild.
// `id` is the stable identity (insertion order), used for history and output.
struct ParticleStore {
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> omega;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inv_mass;
  std::vector<double> inv_inertia;
  std::vector<std::uint32_t> material;
  std::vector<std::uint32_t> family;
  std::vector<std::uint32_t> id;
  // Index of the clump body the sphere belongs to (BodyStore), or -1 for a free sphere. A
  // member's mass field holds the body's mass (so every contact's m* uses body masses); its
  // motion is set from the body, never integrated on its own.
  std::vector<std::int32_t> body;
  std::vector<WallContactSlot> wall_slots;  // kWallSlots per particle
  // Bit k set while wall slot k holds a contact: lets the hot loop skip free slots unread.
  std::vector<std::uint8_t> wall_slot_mask;
  std::vector<MeshContactSlot> mesh_slots;  // kMeshSlots per particle
  // Bit k set while mesh slot k holds a contact (its `mesh` is not -1). Few spheres touch a
  // mesh, and the step would otherwise read every sphere's four slots (352 B) to find them free.
  std::vector<std::uint8_t> mesh_slot_mask;

  std::size_t size() const { return position.size(); }
  void push_back(const ParticleSpec& spec, double density_kg_m3, std::uint32_t new_id);
  // A clump member: body index and the body's mass.
  void push_back_member(const ParticleSpec& spec, std::int32_t body_index, double body_mass_kg,
                        std::uint32_t new_id);
  // Reorders every field: new index k takes the particle at old index order[k].
  // `threads` permute the fields side by side (each field by one thread).
  void permute(const std::vector<std::uint32_t>& order, int threads = 1);
  // Sets mesh_slot_mask from the slots (a checkpoint holds the slots only).
  void derive_mesh_slot_mask();
  std::size_t memory_bytes() const;
};

}  // namespace plowshare::dem
