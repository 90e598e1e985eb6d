#pragma once

#include <vector>

#include "dem/ContactModelSettings.h"
#include "dem/Material.h"
#include "dem/PairCoefficients.h"
#include "dem/Result.h"

namespace plowshare::dem {

// Materials plus the coefficients of every particle-particle and particle-wall pair.
// Particle-wall pairs are a separate table because the paper sets wall friction apart.
class MaterialTable {
 public:
  static Result<MaterialTable> create(const std::vector<Material>& materials,
                                      const std::vector<PairProperties>& particle_pairs,
                                      const std::vector<PairProperties>& wall_pairs,
                                      DampingModel damping);

  const PairCoefficients& particle_pair(unsigned a, unsigned b) const {
    return particle_pairs_[a * count_ + b];
  }
  const PairCoefficients& wall_pair(unsigned particle_material, unsigned wall_material) const {
    return wall_pairs_[particle_material * count_ + wall_material];
  }
  // The particle pairs as one row-major table: the pair (a, b) is entry a * size() + b.
  const PairCoefficients* particle_pair_table() const { return particle_pairs_.data(); }
  const Material& material(unsigned i) const { return materials_[i]; }
  unsigned size() const { return count_; }

 private:
  std::vector<Material> materials_;
  std::vector<PairCoefficients> particle_pairs_;
  std::vector<PairCoefficients> wall_pairs_;
  unsigned count_ = 0;
};

}  // namespace plowshare::dem
