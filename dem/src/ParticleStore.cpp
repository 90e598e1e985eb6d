#include "dem/ParticleStore.h"

#include <algorithm>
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
  mesh_slot_mask.push_back(0);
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

// The cycles of a permutation (new index k takes old index order[k]) that move anything, as
// runs of indices: within a run, each index takes the element of the next, the last that of
// the first. Found once and applied to every field in place.
struct PermutationCycles {
  std::vector<std::uint32_t> points;
  std::vector<std::uint32_t> run_end;
};

PermutationCycles cycles_of(const std::vector<std::uint32_t>& order) {
  PermutationCycles c;
  std::vector<std::uint8_t> seen(order.size(), 0);
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    if (seen[k] || order[k] == k) continue;
    std::uint32_t j = k;
    do {
      c.points.push_back(j);
      seen[j] = 1;
      j = order[j];
    } while (j != k);
    c.run_end.push_back(std::uint32_t(c.points.size()));
  }
  return c;
}

// Elements per particle: `per` consecutive entries of `field` belong to each particle.
template <typename T>
void permute_in_place(std::vector<T>& field, const PermutationCycles& c, std::size_t per = 1) {
  if (field.empty()) return;
  std::size_t begin = 0;
  for (const std::uint32_t end : c.run_end) {
    for (std::size_t w = 0; w < per; ++w) {
      T first = field[c.points[begin] * per + w];
      for (std::size_t q = begin; q + 1 < end; ++q)
        field[c.points[q] * per + w] = field[c.points[q + 1] * per + w];
      field[c.points[end - 1] * per + w] = first;
    }
    begin = end;
  }
}

// The slot blocks of the spheres that hold a contact (a bit in `mask`), each to its new place;
// every other block is free, and a free slot is always the default one (a contact that ends
// leaves `{}` behind), so moving free blocks about would change nothing. The blocks taken are
// kept aside, their old places freed, then written to the new ones: a new place may be the old
// place of another block taken. `mask` is the old order's.
template <typename Slot, int kSlots>
void permute_occupied_slots(std::vector<Slot>& slots, const std::vector<std::uint8_t>& mask,
                            const std::vector<std::uint32_t>& order) {
  static thread_local std::vector<std::uint32_t> taken_to;  // capacity kept between rebuilds
  static thread_local std::vector<Slot> taken;
  taken_to.clear();
  taken.clear();
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    const std::uint32_t o = order[k];
    if (mask[o] == 0 || o == k) continue;
    taken_to.push_back(k);
    for (int s = 0; s < kSlots; ++s) taken.push_back(slots[std::size_t(o) * kSlots + s]);
  }
  for (const std::uint32_t k : taken_to)
    for (int s = 0; s < kSlots; ++s) slots[std::size_t(order[k]) * kSlots + s] = Slot{};
  for (std::size_t q = 0; q < taken_to.size(); ++q)
    for (int s = 0; s < kSlots; ++s) slots[std::size_t(taken_to[q]) * kSlots + s] = taken[q * kSlots + s];
}

}  // namespace

// In place: a rebuild of a settled or slowly moving bed moves few particles, and copying every
// field through scratch arrays allocated at each rebuild (the wall and mesh slots are 544 B per
// particle) spent much of a large settle's time in page faults.
void ParticleStore::permute(const std::vector<std::uint32_t>& order, int threads) {
  const PermutationCycles c = cycles_of(order);
  if (c.points.empty()) return;
  // The slots are most of the bytes (352 of the mesh, 192 of the walls per particle), but only
  // the few spheres holding a contact have anything in them: those blocks are moved alone,
  // before the masks that say which they are.
#pragma omp parallel num_threads(std::max(1, threads))
#pragma omp single
  {
#pragma omp task
    {
      permute_occupied_slots<MeshContactSlot, kMeshSlots>(mesh_slots, mesh_slot_mask, order);
      permute_occupied_slots<WallContactSlot, kWallSlots>(wall_slots, wall_slot_mask, order);
      permute_in_place(wall_slot_mask, c);
      permute_in_place(mesh_slot_mask, c);
    }
#pragma omp task
    {
      permute_in_place(position, c);
      permute_in_place(velocity, c);
      permute_in_place(omega, c);
      permute_in_place(force, c);
      permute_in_place(torque, c);
    }
#pragma omp task
    {
      permute_in_place(radius, c);
      permute_in_place(mass, c);
      permute_in_place(inv_mass, c);
      permute_in_place(inv_inertia, c);
      permute_in_place(material, c);
      permute_in_place(family, c);
      permute_in_place(id, c);
      permute_in_place(body, c);
    }
  }
}

void ParticleStore::derive_mesh_slot_mask() {
  mesh_slot_mask.assign(size(), 0);
  for (std::size_t i = 0; i < size(); ++i)
    for (int k = 0; k < kMeshSlots; ++k)
      if (mesh_slots[i * kMeshSlots + k].mesh >= 0) mesh_slot_mask[i] |= std::uint8_t(1u << k);
}

std::size_t ParticleStore::memory_bytes() const {
  return position.capacity() * sizeof(Vec3) * 5 + radius.capacity() * sizeof(double) * 4 +
         material.capacity() * sizeof(std::uint32_t) * 4 +
         wall_slots.capacity() * sizeof(WallContactSlot) + wall_slot_mask.capacity() + mesh_slot_mask.capacity() +
         mesh_slots.capacity() * sizeof(MeshContactSlot);
}

}  // namespace plowshare::dem
