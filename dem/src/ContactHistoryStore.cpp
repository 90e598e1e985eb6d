#include "dem/ContactHistoryStore.h"

#include <algorithm>

namespace plowshare::dem {
namespace {
ContactState flipped(const ContactState& s) {
  ContactState f = s;
  f.tangential_m = -s.tangential_m;
  f.rolling_nm = -s.rolling_nm;
  return f;
}
}  // namespace

std::vector<KeyedContact> ContactHistoryStore::export_keyed(const NeighborList& list,
                                                            const ParticleStore& p) const {
  std::vector<KeyedContact> out;
  const auto& rows = list.row_start();
  const auto& partner = list.partner();
  if (states_.size() != partner.size()) return out;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    for (std::uint32_t k = rows[i]; k < rows[i + 1]; ++k) {
      if (states_[k].age_s <= 0.0) continue;
      const ContactState s = state(k);
      const std::uint32_t a = p.id[i];
      const std::uint32_t b = p.id[partner[k]];
      if (a < b)
        out.push_back({a, b, s});
      else
        out.push_back({b, a, flipped(s)});
    }
  }
  std::sort(out.begin(), out.end(), keyed_before);
  return out;
}

void ContactHistoryStore::import_keyed(const std::vector<KeyedContact>& keyed,
                                       const NeighborList& list, const ParticleStore& p,
                                       std::uint32_t id_count, bool keep_rolling) {
  const auto& rows = list.row_start();
  const auto& partner = list.partner();
  states_.assign(partner.size(), PairHistory{});
  if (keep_rolling)
    rolling_.assign(partner.size(), Vec3{});
  else
    rolling_.clear();
  active_.assign(partner.size(), 0);
  if (keyed.empty()) return;
  key_start_.assign(std::size_t(id_count) + 1, 0);
  for (const auto& c : keyed) ++key_start_[c.low_id + 1];
  for (std::size_t k = 0; k < id_count; ++k) key_start_[k + 1] += key_start_[k];
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    for (std::uint32_t k = rows[i]; k < rows[i + 1]; ++k) {
      const std::uint32_t a = p.id[i];
      const std::uint32_t b = p.id[partner[k]];
      const std::uint32_t low = std::min(a, b);
      const std::uint32_t high = std::max(a, b);
      for (std::uint32_t q = key_start_[low]; q < key_start_[low + 1]; ++q) {
        if (keyed[q].high_id != high) continue;
        set_state(k, a == low ? keyed[q].state : flipped(keyed[q].state));
        active_[k] = 1;
        break;
      }
    }
  }
}

}  // namespace plowshare::dem
