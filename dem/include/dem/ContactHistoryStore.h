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

// Per-pair state aligned with the neighbour list, carried across rebuilds by particle id.
class ContactHistoryStore {
 public:
  std::vector<ContactState>& states() { return states_; }
  const std::vector<ContactState>& states() const { return states_; }
  // One byte per pair, set while in contact: non-touching pairs never read their state.
  std::vector<std::uint8_t>& active() { return active_; }

  // Active contacts (age > 0) of the current list, keyed by id, sorted by (low, high).
  std::vector<KeyedContact> export_keyed(const NeighborList& list,
                                         const ParticleStore& particles) const;
  // Sizes the store to the list and fills it from keyed contacts sorted by keyed_before
  // (others start empty).
  void import_keyed(const std::vector<KeyedContact>& keyed, const NeighborList& list,
                    const ParticleStore& particles, std::uint32_t id_count);

 private:
  std::vector<ContactState> states_;
  std::vector<std::uint8_t> active_;
  std::vector<std::uint32_t> key_start_;
};

}  // namespace plowshare::dem
