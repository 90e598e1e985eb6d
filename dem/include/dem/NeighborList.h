#pragma once

#include <cmath>

#include <cstdint>
#include <vector>

#include "dem/ParticleStore.h"

namespace plowshare::dem {

// Half Verlet list from a cell grid. Particles are first re-sorted by cell (z-major), so that
// every partner j of i comes from i's own cell or one of the 13 "forward" cells and therefore
// j > i: a thread owning a range of i writes below its range only to itself.
class NeighborList {
 public:
  // Whether a position can be placed on the grid: finite and within 1e300 m on each axis (the
  // differences of farther ones can overflow). A particle off the grid is kept out of the grid's
  // extent and meets nobody; a run with one cannot go on (Simulation::non_finite_state).
  static bool on_grid(const Vec3& x) {
    constexpr double kFarthest_m = 1e300;
    return std::fabs(x.x) <= kFarthest_m && std::fabs(x.y) <= kFarthest_m && std::fabs(x.z) <= kFarthest_m;
  }

  // Sorts `particles` by cell (stable, so equal input gives equal order) and builds the list of
  // pairs closer than r_i + r_j + skin. `order` receives new-to-old indices.
  void rebuild(ParticleStore& particles, double skin_m, int threads,
               std::vector<std::uint32_t>& order);

  const std::vector<std::uint32_t>& row_start() const { return row_start_; }
  const std::vector<std::uint32_t>& partner() const { return partner_; }
  // The row (i) of each pair: lets a loop run over a range of pairs without a loop per row.
  const std::vector<std::uint32_t>& owner() const { return owner_; }
  std::size_t pair_count() const { return partner_.size(); }
  // The largest particle radius at the last rebuild (0 with no particles).
  double max_radius_m() const { return max_radius_m_; }
  std::size_t memory_bytes() const;

 private:
  std::vector<std::uint32_t> cell_of_;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> row_start_;
  std::vector<std::uint32_t> partner_;
  std::vector<std::uint32_t> owner_;
  std::vector<std::uint32_t> count_;
  std::vector<std::uint32_t> cell_fill_;  // the counting sort's next slot per cell
  std::vector<std::vector<std::uint32_t>> thread_partner_;  // per thread, kept between rebuilds
  std::vector<std::size_t> thread_pairs_;                   // where each thread's pairs begin
  int nx_ = 1, ny_ = 1, nz_ = 1;
  double max_radius_m_ = 0.0;
};

}  // namespace plowshare::dem
