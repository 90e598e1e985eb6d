// ParticleStore::permute reorders every field in place by following the permutation's cycles:
// new index k takes the particle at old index order[k], for fixed points, swaps and longer
// cycles alike, the per-particle slot blocks included (those holding contacts moved alone,
// the free ones left as they are), on one thread or with the fields shared out to two.
#include <gtest/gtest.h>

#include <vector>

#include "dem/ParticleStore.h"

namespace plowshare::dem {
namespace {

// Seven particles whose every field says which particle it is.
ParticleStore labelled_store() {
  ParticleStore p;
  for (std::uint32_t k = 0; k < 7; ++k) {
    ParticleSpec s;
    s.position_m = {double(k), 0.1 * k, 0.01 * k};
    s.velocity_m_s = {10.0 + k, 0, 0};
    s.omega_rad_s = {0, 20.0 + k, 0};
    s.radius_m = 0.001 * (k + 1);
    s.material = k % 3;
    s.family = 100 + k;
    p.push_back(s, 1000.0, 1000 + k);
    p.force.back() = {30.0 + k, 0, 0};
    p.torque.back() = {0, 0, 40.0 + k};
    p.body.back() = std::int32_t(k) - 3;
    // Slots in use as their masks say (particle 0 holds none, odd ones mesh contacts); a free
    // slot is the default one, as the engine leaves it.
    p.wall_slot_mask.back() = std::uint8_t(k);
    for (int w = 0; w < kWallSlots; ++w) {
      if (!(k >> w & 1)) continue;
      WallContactSlot& slot = p.wall_slots[k * kWallSlots + w];
      slot.face = std::int32_t(10 * k + w);
      slot.state.age_s = k + 0.1 * w;
    }
    p.mesh_slot_mask.back() = k % 2 == 1 ? std::uint8_t(k) : 0;
    for (int m = 0; m < kMeshSlots; ++m) {
      if (!(p.mesh_slot_mask.back() >> m & 1)) continue;
      MeshContactSlot& slot = p.mesh_slots[k * kMeshSlots + m];
      slot.mesh = std::int32_t(10 * k + m);
      slot.point_rest_m = {double(k), double(m), 0};
      slot.state.tangential_m = {0, double(k), double(m)};
    }
  }
  return p;
}

void expect_taken_from(const ParticleStore& after, const ParticleStore& before,
                       const std::vector<std::uint32_t>& order) {
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t o = order[k];
    EXPECT_EQ(after.position[k].x, before.position[o].x) << k;
    EXPECT_EQ(after.velocity[k].x, before.velocity[o].x) << k;
    EXPECT_EQ(after.omega[k].y, before.omega[o].y) << k;
    EXPECT_EQ(after.force[k].x, before.force[o].x) << k;
    EXPECT_EQ(after.torque[k].z, before.torque[o].z) << k;
    EXPECT_EQ(after.radius[k], before.radius[o]) << k;
    EXPECT_EQ(after.mass[k], before.mass[o]) << k;
    EXPECT_EQ(after.inv_mass[k], before.inv_mass[o]) << k;
    EXPECT_EQ(after.inv_inertia[k], before.inv_inertia[o]) << k;
    EXPECT_EQ(after.material[k], before.material[o]) << k;
    EXPECT_EQ(after.family[k], before.family[o]) << k;
    EXPECT_EQ(after.id[k], before.id[o]) << k;
    EXPECT_EQ(after.body[k], before.body[o]) << k;
    EXPECT_EQ(after.wall_slot_mask[k], before.wall_slot_mask[o]) << k;
    EXPECT_EQ(after.mesh_slot_mask[k], before.mesh_slot_mask[o]) << k;
    for (int w = 0; w < kWallSlots; ++w) {
      EXPECT_EQ(after.wall_slots[k * kWallSlots + w].face,
                before.wall_slots[o * kWallSlots + w].face);
      EXPECT_EQ(after.wall_slots[k * kWallSlots + w].state.age_s,
                before.wall_slots[o * kWallSlots + w].state.age_s);
    }
    for (int m = 0; m < kMeshSlots; ++m) {
      EXPECT_EQ(after.mesh_slots[k * kMeshSlots + m].mesh,
                before.mesh_slots[o * kMeshSlots + m].mesh);
      EXPECT_EQ(after.mesh_slots[k * kMeshSlots + m].point_rest_m.y,
                before.mesh_slots[o * kMeshSlots + m].point_rest_m.y);
      EXPECT_EQ(after.mesh_slots[k * kMeshSlots + m].state.tangential_m.z,
                before.mesh_slots[o * kMeshSlots + m].state.tangential_m.z);
    }
  }
}

TEST(ParticleStorePermute, FixedPointsASwapAndAFourCycle) {
  const ParticleStore before = labelled_store();
  // 0 stays; 1 and 5 swap; 2 -> 3 -> 6 -> 4 -> 2 (new 2 takes old 3, and so on).
  const std::vector<std::uint32_t> order = {0, 5, 3, 6, 2, 1, 4};
  ParticleStore after = before;
  after.permute(order);
  expect_taken_from(after, before, order);
}

TEST(ParticleStorePermute, IdentityLeavesEverythingAndReverseTwiceRestores) {
  const ParticleStore before = labelled_store();
  ParticleStore p = before;
  p.permute({0, 1, 2, 3, 4, 5, 6});
  expect_taken_from(p, before, {0, 1, 2, 3, 4, 5, 6});
  const std::vector<std::uint32_t> reverse = {6, 5, 4, 3, 2, 1, 0};
  p.permute(reverse);
  expect_taken_from(p, before, reverse);
  p.permute(reverse);
  expect_taken_from(p, before, {0, 1, 2, 3, 4, 5, 6});
}

TEST(ParticleStorePermuteThreaded, FieldsPermutedOnTwoThreadsAsOnOne) {
  const ParticleStore before = labelled_store();
  const std::vector<std::uint32_t> order = {0, 5, 3, 6, 2, 1, 4};
  ParticleStore after = before;
  after.permute(order, 2);
  expect_taken_from(after, before, order);
}

}  // namespace
}  // namespace plowshare::dem
