#include "dem/ParticleStore.h"

#include <numbers>

namespace plowshare::dem {

void ParticleStore::push_back(const ParticleSpec& s, double density_kg_m3, std::uint32_t new_id) {
  const double r = s.radius_m;
  const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * density_kg_m3;
  position.push_back(s.position_m);
  velocity.push_back(s.velocity_m_s);
  omega.push_back(s.omega_rad_s);
  force.push_back({});
  torque.push_back({});
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  material.push_back(s.material);
  family.push_back(s.family);
  id.push_back(new_id);
  body.push_back(-1);
  for (int k = 0; k < kWallSlots; ++k) wall_slots.push_back({});
  wall_slot_mask.push_back(0);
  for (int k = 0; k < kMeshSlots; ++k) mesh_slots.push_back({});
}

void ParticleStore::push_back_member(const ParticleSpec& s, std::int32_t body_index,
                                     double body_mass_kg, std::uint32_t new_id) {
  push_back(s, 1.0, new_id);
  mass.back() = body_mass_kg;
  inv_mass.back() = 1.0 / body_mass_kg;
  inv_inertia.back() = 0.0;  // unused: members turn with their body
  body.back() = body_index;
}

namespace {
template <typename T>
void permute_field(std::vector<T>& field, const std::vector<std::uint32_t>& order,
                   std::vector<T>& scratch) {
  scratch.resize(field.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = field[order[k]];
  field.swap(scratch);
}
}  // namespace

void ParticleStore::permute(const std::vector<std::uint32_t>& order) {
  {
    std::vector<Vec3> s;
    permute_field(position, order, s);
    permute_field(velocity, order, s);
    permute_field(omega, order, s);
    permute_field(force, order, s);
    permute_field(torque, order, s);
  }
  {
    std::vector<double> s;
    permute_field(radius, order, s);
    permute_field(mass, order, s);
    permute_field(inv_mass, order, s);
    permute_field(inv_inertia, order, s);
  }
  {
    std::vector<std::uint32_t> s;
    permute_field(material, order, s);
    permute_field(family, order, s);
    permute_field(id, order, s);
  }
  {
    std::vector<std::int32_t> s;
    permute_field(body, order, s);
  }
  {
    std::vector<std::uint8_t> s;
    permute_field(wall_slot_mask, order, s);
  }
  std::vector<WallContactSlot> slots(wall_slots.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int w = 0; w < kWallSlots; ++w)
      slots[k * kWallSlots + w] = wall_slots[std::size_t(order[k]) * kWallSlots + w];
  wall_slots.swap(slots);
  std::vector<MeshContactSlot> mslots(mesh_slots.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int w = 0; w < kMeshSlots; ++w)
      mslots[k * kMeshSlots + w] = mesh_slots[std::size_t(order[k]) * kMeshSlots + w];
  mesh_slots.swap(mslots);
}

std::size_t ParticleStore::memory_bytes() const {
  return position.capacity() * sizeof(Vec3) * 5 + radius.capacity() * sizeof(double) * 4 +
         material.capacity() * sizeof(std::uint32_t) * 4 +
         wall_slots.capacity() * sizeof(WallContactSlot) + wall_slot_mask.capacity() +
         mesh_slots.capacity() * sizeof(MeshContactSlot);
}

}  // namespace plowshare::dem
