// The touching-pair pass of the contact loop (TouchingPairs::collect) against a plain
// reference: for every block of list rows it must keep exactly the touching pairs, in list
// order, mark them active, and clear the history of pairs that were touching and are now apart,
// leaving every other history alone. Spheres all alike take the eight-at-a-time path in builds
// with AVX-512 and the four-at-a-time one in builds with AVX2 alone (the rest of a block, and
// other builds, the pair-by-pair loop); both must agree with the reference and with each other.
#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include "dem/ContactHistoryStore.h"
#include "dem/TouchingPairs.h"

namespace plowshare::dem {
namespace {

struct Bed {
  ParticleStore particles;
  std::vector<std::uint32_t> rows, partner, owner;
};

// Spheres at random in a cube, and their half list (j > i) within radius sum + skin.
Bed random_bed(std::size_t n, bool alike, unsigned seed) {
  Bed b;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(0.0, 0.02);
  std::uniform_real_distribution<double> radius(0.8e-3, 1.2e-3);
  for (std::size_t i = 0; i < n; ++i) {
    b.particles.position.push_back({coordinate(random), coordinate(random), coordinate(random)});
    b.particles.radius.push_back(alike ? 1e-3 : radius(random));
  }
  const double skin_m = 0.6e-3;
  b.rows.push_back(0);
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = i + 1; j < n; ++j) {
      const double cut = b.particles.radius[i] + b.particles.radius[j] + skin_m;
      if (norm2(b.particles.position[j] - b.particles.position[i]) < cut * cut) {
        b.partner.push_back(j);
        b.owner.push_back(i);
      }
    }
    b.rows.push_back(std::uint32_t(b.partner.size()));
  }
  return b;
}

bool touching(const ParticleStore& p, std::uint32_t i, std::uint32_t j) {
  const double rsum = p.radius[i] + p.radius[j];
  return norm2(p.position[j] - p.position[i]) < rsum * rsum;
}

// Every third pair active before the pass, each history marked with its index.
ContactHistoryStore marked_histories(std::size_t pairs) {
  ContactHistoryStore h;
  h.states().resize(pairs);
  h.active().resize(pairs);
  for (std::size_t k = 0; k < pairs; ++k) {
    h.states()[k].tangential_m = {double(k) + 1.0, 2.0, 3.0};
    h.states()[k].age_s = 1.0;
    h.active()[k] = k % 3 == 0 ? 1 : 0;
  }
  return h;
}

using PairList = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// Runs the pass block by block (128 rows, as the engine) and checks each block; returns every
// pair it kept.
PairList collect_and_check(const Bed& b, UniformSpheres uniform, std::size_t& reset_count) {
  const ParticleStore& p = b.particles;
  ContactHistoryStore h = marked_histories(b.partner.size());
  const std::vector<std::uint8_t> was_active = h.active();
  TouchingPairs pairs;
  PairList kept;
  const std::uint32_t n = std::uint32_t(p.position.size());
  for (std::uint32_t block = 0; block < n; block += 128) {
    const std::uint32_t block_end = std::min<std::uint32_t>(block + 128, n);
    const std::size_t count = pairs.collect(p, b.rows, b.partner, b.owner, block, block_end, h, uniform);
    PairList expected, got;
    std::vector<std::uint32_t> expected_index, got_index;
    for (std::uint32_t k = b.rows[block]; k < b.rows[block_end]; ++k)
      if (touching(p, b.owner[k], b.partner[k])) {
        expected.emplace_back(b.owner[k], b.partner[k]);
        expected_index.push_back(k);
      }
    for (std::size_t c = 0; c < count; ++c) {
      got.emplace_back(pairs.first(c), pairs.second(c));
      got_index.push_back(pairs.list_index(c));
    }
    EXPECT_EQ(got, expected) << "rows " << block << " to " << block_end;
    EXPECT_EQ(got_index, expected_index) << "rows " << block << " to " << block_end;
    kept.insert(kept.end(), got.begin(), got.end());
  }
  for (std::size_t k = 0; k < b.partner.size(); ++k) {
    const bool now = touching(p, b.owner[k], b.partner[k]);
    EXPECT_EQ(h.active()[k], now ? 1 : 0) << "pair " << k;
    const PairHistory& s = h.states()[k];
    if (was_active[k] && !now) {
      ++reset_count;
      EXPECT_EQ(s.tangential_m.x, 0.0) << "pair " << k << " apart keeps its history";
      EXPECT_EQ(s.age_s, 0.0) << "pair " << k;
    } else {
      EXPECT_EQ(s.tangential_m.x, double(k) + 1.0) << "pair " << k << " lost its history";
      EXPECT_EQ(s.age_s, 1.0) << "pair " << k;
    }
  }
  return kept;
}

TEST(TouchingPairsCollect, KeepsTheTouchingPairsInListOrderAndClearsThoseThatParted) {
  const Bed alike = random_bed(700, true, 3);
  // Enough pairs per block for the eight- and four-at-a-time paths, and of both outcomes.
  ASSERT_GT(alike.partner.size(), 700u);
  std::size_t resets = 0, resets_general = 0;
  const PairList uniform = collect_and_check(alike, UniformSpheres{true, 1e-3, 1e-5}, resets);
  const PairList general = collect_and_check(alike, UniformSpheres{}, resets_general);
  EXPECT_EQ(uniform, general);
  // The bed has both outcomes, and active pairs now apart whose histories must go (the counts
  // come from the reference, so these check the bed, not the pass).
  EXPECT_GT(uniform.size(), 200u);
  EXPECT_LT(uniform.size(), alike.partner.size());
  EXPECT_GT(resets, 20u);
}

TEST(TouchingPairsCollect, SpheresOfManyRadii) {
  const Bed mixed = random_bed(700, false, 5);
  std::size_t resets = 0;
  const PairList kept = collect_and_check(mixed, UniformSpheres{}, resets);
  // As above: the bed has cases of each kind.
  EXPECT_GT(kept.size(), 200u);
  EXPECT_GT(resets, 20u);
}

}  // namespace
}  // namespace plowshare::dem
