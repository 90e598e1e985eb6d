#pragma once

#include <cmath>

#include "dem/PairCoefficients.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

// Tangential slot: Mindlin no-slip spring k_t = 8 G* sqrt(R* delta) with a dashpot, a
// displacement history that is rotated onto the current contact plane, and a Coulomb cap
// mu |F_n| that rescales the history (as the paper's engine: xi = -(F_t + gamma_t v_t) / k_t).
struct MindlinTangential {
  static void rotate_onto_plane(Vec3& v, const Vec3& n) {
    const double len2_old = norm2(v);
    if (len2_old <= 0.0) return;
    v -= dot(v, n) * n;
    const double len2_new = norm2(v);
    if (len2_new > 0.0) v *= std::sqrt(len2_old / len2_new);
  }

  // Returns the tangential force on i; updates the history `xi`.
  static Vec3 force(const PairCoefficients& c, double sqrt_rd, double gamma_t, double fn_abs,
                    const Vec3& n, const Vec3& vt, double dt_s, Vec3& xi) {
    rotate_onto_plane(xi, n);
    xi += dt_s * vt;
    const double kt = 8.0 * c.effective_shear_pa * sqrt_rd;
    Vec3 ft = -kt * xi - gamma_t * vt;
    const double ft_mag2 = norm2(ft);
    const double ft_max = c.friction * fn_abs;
    if (ft_mag2 > ft_max * ft_max) {
      ft *= ft_max / std::sqrt(ft_mag2);
      xi = (-1.0 / kt) * (ft + gamma_t * vt);
    }
    return ft;
  }
};

}  // namespace plowshare::dem
