#include "dem/NeighborList.h"

#include <algorithm>
#include <cmath>

namespace plowshare::dem {

void NeighborList::rebuild(ParticleStore& p, double skin_m, int threads,
                           std::vector<std::uint32_t>& order) {
  const std::size_t n = p.size();
  order.resize(n);
  row_start_.assign(n + 1, 0);
  partner_.clear();
  if (n == 0) return;

  Vec3 lo = p.position[0];
  Vec3 hi = p.position[0];
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
    r_max = std::max(r_max, p.radius[i]);
  }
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
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = p.position[i] - lo;
    const int ix = std::min(nx_ - 1, int(d.x * inv_h));
    const int iy = std::min(ny_ - 1, int(d.y * inv_h));
    const int iz = std::min(nz_ - 1, int(d.z * inv_h));
    cell_of_[i] = std::uint32_t(ix + nx_ * (iy + ny_ * iz));
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[cell_of_[i]]++] = std::uint32_t(i);
  }
  p.permute(order);
  for (std::size_t c = 0; c < cells; ++c)
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) cell_of_[k] = c;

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
    auto scan = [&](std::uint32_t cell, std::uint32_t first) {
      for (std::uint32_t j = first; j < cell_start_[cell + 1]; ++j) {
        const double cut = ri + p.radius[j];
        if (norm2(p.position[j] - xi) < cut * cut && (bi < 0 || p.body[j] != bi)) emit(j);
      }
    };
    scan(c, std::uint32_t(i + 1));
    for (int dz = 0; dz <= 1; ++dz)
      for (int dy = (dz == 0 ? 0 : -1); dy <= 1; ++dy)
        for (int dx = (dz == 0 && dy == 0 ? 1 : -1); dx <= 1; ++dx) {
          const int jx = ix + dx, jy = iy + dy, jz = iz + dz;
          if (jx < 0 || jy < 0 || jz < 0 || jx >= nx || jy >= ny || jz >= nz) continue;
          const std::uint32_t cell = std::uint32_t(jx + nx * (jy + ny * jz));
          scan(cell, cell_start_[cell]);
        }
  };
  const long long nn = (long long)n;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long i = 0; i < nn; ++i) {
    std::uint32_t k = 0;
    visit(std::size_t(i), [&](std::uint32_t) { ++k; });
    count_[i] = k;
  }
  for (std::size_t i = 0; i < n; ++i) row_start_[i + 1] = row_start_[i] + count_[i];
  partner_.resize(row_start_[n]);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long i = 0; i < nn; ++i) {
    std::uint32_t k = row_start_[i];
    visit(std::size_t(i), [&](std::uint32_t j) { partner_[k++] = j; });
  }
}

std::size_t NeighborList::memory_bytes() const {
  return (cell_of_.capacity() + cell_start_.capacity() + row_start_.capacity() +
          partner_.capacity() + count_.capacity()) *
         sizeof(std::uint32_t);
}

}  // namespace plowshare::dem
