#include "dem/NeighborList.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace plowshare::dem {


void NeighborList::rebuild(ParticleStore& p, double skin_m, int threads,
                           std::vector<std::uint32_t>& order) {
  threads = std::max(1, threads);
  const std::size_t n = p.size();
  order.resize(n);
  row_start_.assign(n + 1, 0);
  partner_.clear();
  max_radius_m_ = 0.0;
  if (n == 0) return;

  // Minima and maxima are exact in any order: the threads cannot change the grid. A particle
  // off the grid (a run that blew up) is left out of the grid's extent and put in its first
  // cell, where it meets nobody: the extent stays finite, and the run's own state check
  // (Simulation::non_finite_state) says what happened instead of the grid growing forever.
  double lo_x = INFINITY, lo_y = INFINITY, lo_z = INFINITY;
  double hi_x = -INFINITY, hi_y = -INFINITY, hi_z = -INFINITY;
  double r_max = 0.0;
  const long long nn = (long long)n;
#pragma omp parallel for schedule(static) num_threads(threads) \
    reduction(min : lo_x, lo_y, lo_z) reduction(max : hi_x, hi_y, hi_z, r_max)
  for (long long ii = 0; ii < nn; ++ii) {
    const Vec3& x = p.position[std::size_t(ii)];
    if (!on_grid(x)) continue;
    lo_x = std::min(lo_x, x.x);
    lo_y = std::min(lo_y, x.y);
    lo_z = std::min(lo_z, x.z);
    hi_x = std::max(hi_x, x.x);
    hi_y = std::max(hi_y, x.y);
    hi_z = std::max(hi_z, x.z);
    r_max = std::max(r_max, p.radius[std::size_t(ii)]);
  }
  if (!(lo_x <= hi_x)) lo_x = lo_y = lo_z = hi_x = hi_y = hi_z = 0.0;  // no finite position at all
  const Vec3 lo{lo_x, lo_y, lo_z};
  const Vec3 hi{hi_x, hi_y, hi_z};
  max_radius_m_ = r_max;
  double h = 2.0 * r_max + skin_m;
  // Scattered particles would need a huge grid: coarsen until the grid is at most ~4 cells
  // per particle (correct, only slower).
  const double max_cells = std::max<double>(64.0, 4.0 * double(n));
  for (;;) {
    const double cx = std::floor((hi.x - lo.x) / h) + 1;
    const double cy = std::floor((hi.y - lo.y) / h) + 1;
    const double cz = std::floor((hi.z - lo.z) / h) + 1;
    if (cx * cy * cz <= max_cells) {
      nx_ = int(cx);
      ny_ = int(cy);
      nz_ = int(cz);
      break;
    }
    h *= 1.25;
  }
  const std::size_t cells = std::size_t(nx_) * ny_ * nz_;
  const double inv_h = 1.0 / h;
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long ii = 0; ii < nn; ++ii) {
    const std::size_t i = std::size_t(ii);
    const Vec3 d = p.position[i] - lo;
    if (!on_grid(p.position[i])) {
      cell_of_[i] = 0;
      continue;
    }
    const int ix = std::min(nx_ - 1, int(d.x * inv_h));
    const int iy = std::min(ny_ - 1, int(d.y * inv_h));
    const int iz = std::min(nz_ - 1, int(d.z * inv_h));
    cell_of_[i] = std::uint32_t(ix + nx_ * (iy + ny_ * iz));
  }
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[cell_fill_[cell_of_[i]]++] = std::uint32_t(i);
  p.permute(order, threads);
  const long long cell_count = (long long)cells;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long c = 0; c < cell_count; ++c)
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) cell_of_[k] = std::uint32_t(c);

  count_.assign(n, 0);
  const int nx = nx_, ny = ny_, nz = nz_;
  // Two passes (count, then fill) so that both run in parallel without locks.
  auto visit = [&](std::size_t i, auto&& emit) {
    const std::uint32_t c = cell_of_[i];
    const int ix = int(c % nx);
    const int iy = int((c / nx) % ny);
    const int iz = int(c / (std::size_t(nx) * ny));
    const Vec3 xi = p.position[i];
    const double ri = p.radius[i] + skin_m;
    // Members of one clump never interact: their pairs are left out here, once per rebuild.
    const std::int32_t bi = p.body[i];
    auto scan = [&](std::uint32_t first, std::uint32_t end) {
      for (std::uint32_t j = first; j < end; ++j) {
        const double cut = ri + p.radius[j];
        if (norm2(p.position[j] - xi) < cut * cut && (bi < 0 || p.body[j] != bi)) emit(j);
      }
    };
    // The cells of one x row lie side by side in particle order, so the stencil's cells of a
    // row are one run of particles: at most five runs instead of fourteen cells of two or
    // three particles each, in the same order (the same list).
    const int x0 = std::max(ix - 1, 0), x1 = std::min(ix + 1, nx - 1);
    const std::uint32_t row0 = std::uint32_t(nx * (iy + ny * iz));
    scan(std::uint32_t(i + 1), cell_start_[row0 + std::uint32_t(x1) + 1]);  // own cell, then +x
    for (int dz = 0; dz <= 1; ++dz)
      for (int dy = (dz == 0 ? 1 : -1); dy <= 1; ++dy) {
        const int jy = iy + dy, jz = iz + dz;
        if (jy < 0 || jz < 0 || jy >= ny || jz >= nz) continue;
        const std::uint32_t row = std::uint32_t(nx * (jy + ny * jz));
        scan(cell_start_[row + std::uint32_t(x0)], cell_start_[row + std::uint32_t(x1) + 1]);
      }
  };
  // One pass: each thread lists the partners of its own rows in a buffer of its own, then
  // copies them to their place once all counts are known (a count pass and a fill pass would
  // test every distance twice). The lists are those of a serial build, bit for bit.
  if (thread_partner_.size() < std::size_t(threads)) thread_partner_.resize(std::size_t(threads));
  thread_pairs_.assign(std::size_t(threads) + 1, 0);
#pragma omp parallel num_threads(threads)
  {
    const std::size_t t_count = std::size_t(omp_get_num_threads());
    const std::size_t t = std::size_t(omp_get_thread_num());
    const std::size_t i0 = n * t / t_count;
    const std::size_t i1 = n * (t + 1) / t_count;
    // A local vector: the threads' vectors sit side by side, and each push_back writes its own.
    std::vector<std::uint32_t> mine = std::move(thread_partner_[t]);
    mine.clear();
    for (std::size_t i = i0; i < i1; ++i) {
      const std::size_t before = mine.size();
      visit(i, [&](std::uint32_t j) { mine.push_back(j); });
      count_[i] = std::uint32_t(mine.size() - before);
    }
    thread_pairs_[t + 1] = mine.size();
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t s = 0; s < t_count; ++s) thread_pairs_[s + 1] += thread_pairs_[s];
      partner_.resize(thread_pairs_[t_count]);
      owner_.resize(thread_pairs_[t_count]);
      row_start_[n] = std::uint32_t(thread_pairs_[t_count]);
    }
    std::uint32_t k = std::uint32_t(thread_pairs_[t]);
    for (std::size_t i = i0; i < i1; ++i) {
      row_start_[i] = k;
      for (const std::uint32_t end = k + count_[i]; k < end; ++k) owner_[k] = std::uint32_t(i);
    }
    std::copy(mine.begin(), mine.end(), partner_.begin() + std::ptrdiff_t(thread_pairs_[t]));
    thread_partner_[t] = std::move(mine);
  }
}

std::size_t NeighborList::memory_bytes() const {
  std::size_t buffers = 0;
  for (const auto& b : thread_partner_) buffers += b.capacity();
  return (cell_of_.capacity() + cell_start_.capacity() + row_start_.capacity() +
          partner_.capacity() + owner_.capacity() + count_.capacity() + cell_fill_.capacity() + buffers) *
         sizeof(std::uint32_t);
}

}  // namespace plowshare::dem
