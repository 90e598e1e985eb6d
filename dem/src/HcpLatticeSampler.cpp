#include "dem/HcpLatticeSampler.h"

#include <cmath>

namespace plowshare::dem {

std::vector<Vec3> hcp_lattice(const Region& region, double d, double margin_m) {
  std::vector<Vec3> points;
  if (!(d > 0.0)) return points;
  Vec3 lo, hi;
  region.bounds(lo, hi);
  const double dx = d;
  const double dy = d * std::sqrt(3.0) / 2.0;
  const double dz = d * std::sqrt(2.0 / 3.0);
  const long nx = long(std::floor((hi.x - lo.x) / dx)) + 2;
  const long ny = long(std::floor((hi.y - lo.y) / dy)) + 2;
  const long nz = long(std::floor((hi.z - lo.z) / dz)) + 2;
  const Vec3 start = lo + Vec3{margin_m, margin_m, margin_m};
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        const Vec3 p{start.x + i * dx + ((j + k) % 2 == 1 ? 0.5 * dx : 0.0),
                     start.y + j * dy + (k % 2 == 1 ? dy / 3.0 : 0.0), start.z + k * dz};
        if (region.contains(p, margin_m)) points.push_back(p);
      }
  return points;
}

}  // namespace plowshare::dem
