#pragma once

#include <cstdint>
#include <vector>

#include "dem/ContactGeometry.h"
#include "dem/NeighborList.h"
#include "dem/ParticleStore.h"

namespace plowshare::dem {

// A contact's history in a form independent of the particle order: the pair of ids
// (low < high) and the state oriented from low to high.
struct KeyedContact {
  std::uint32_t low_id = 0;
  std::uint32_t high_id = 0;
  ContactState state;
};

// The order of keyed contacts, by low id and then high id; import_keyed needs it.
inline bool keyed_before(const KeyedContact& x, const KeyedContact& y) {
  return x.low_id != y.low_id ? x.low_id < y.low_id : x.high_id < y.high_id;
}

// Per-pair state aligned with the neighbour list, carried across rebuilds by particle id. The
// epsd rolling spring has its own array, empty unless import_keyed was told to keep it.
class ContactHistoryStore {
 public:
  std::vector<PairHistory>& states() { return states_; }
  const std::vector<PairHistory>& states() const { return states_; }
  // The epsd rolling spring torque per pair, as ContactState::rolling_nm; empty when not kept.
  std::vector<Vec3>& rolling() { return rolling_; }
  // One byte per pair, set while in contact: non-touching pairs never read their state.
  std::vector<std::uint8_t>& active() { return active_; }

  // The pair's whole state, as the contact models take it.
  ContactState state(std::size_t k) const {
    return {states_[k].tangential_m, rolling_.empty() ? Vec3{} : rolling_[k], states_[k].age_s};
  }
  void set_state(std::size_t k, const ContactState& s) {
    states_[k] = {s.tangential_m, s.age_s};
    if (!rolling_.empty()) rolling_[k] = s.rolling_nm;
  }

  // Active contacts (age > 0) of the current list, keyed by id, sorted by (low, high).
  std::vector<KeyedContact> export_keyed(const NeighborList& list,
                                         const ParticleStore& particles) const;
  // Sizes the store to the list and fills it from keyed contacts sorted by keyed_before
  // (others start empty); keep_rolling (the epsd model runs) keeps their rolling springs.
  void import_keyed(const std::vector<KeyedContact>& keyed, const NeighborList& list,
                    const ParticleStore& particles, std::uint32_t id_count, bool keep_rolling);
  std::size_t memory_bytes() const {
    return states_.capacity() * sizeof(PairHistory) + rolling_.capacity() * sizeof(Vec3) +
           active_.capacity() + key_start_.capacity() * sizeof(std::uint32_t);
  }

 private:
  std::vector<PairHistory> states_;
  std::vector<Vec3> rolling_;
  std::vector<std::uint8_t> active_;
  std::vector<std::uint32_t> key_start_;
};

}  // namespace plowshare::dem
