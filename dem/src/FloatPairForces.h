#pragma once
// The force law in float that the mixed and the single-precision batch laws share: Hertz, the
// dashpot, Mindlin with its history turned onto the plane and capped, and the rolling torque,
// line for line as the double batch law (TouchingPairs.cpp) has them. What the two laws do
// differently stays with them: where the geometry and the levers come from, and the
// constant-torque model's collision-time gate, which each finds in its own precision.
#include <cmath>

#include "Vec3f.h"
#include "dem/ContactModelSettings.h"
#include "dem/PairCoefficients.h"

namespace plowshare::dem {

struct FloatPairForces {
  Vec3f force;              // on i
  Vec3f torque_only_force;  // constant-torque rolling: acts through the levers only
  Vec3f couple;             // cdt rolling: on i, minus this on j
  Vec3 history_m;           // the tangential history after the step, in double
};

// The history is carried in double between steps: the turn onto the plane is found in float
// and added as a change, and so is the step's shear, so that increments far below the
// history's own size (slow creep under a steady load) still add up; rounded between steps, the
// float law stood heaps 1.1 to 3.1 deg lower (PouredBedTest.cpp).
template <RollingModel kRolling, bool kDamped>
[[gnu::always_inline]] inline FloatPairForces float_pair_forces(
    const PairCoefficients& cc, Vec3f n, float overlap, float r_star, float m_star, Vec3f relative_velocity,
    Vec3f rolling_velocity, Vec3f relative_omega, const Vec3& history_before_m, bool rolling_gate_open,
    double dt_s) {
  const float sqrt_rd = std::sqrt(r_star * overlap);
  const float vn = dot(relative_velocity, n);
  const float elastic_fn = (2.0f / 3.0f) * (2.0f * float(cc.effective_youngs_pa) * sqrt_rd) * overlap;
  float fn = elastic_fn;
  float root_rd_m = 0.0f;
  if constexpr (kDamped) {
    root_rd_m = std::sqrt(sqrt_rd * m_star);
    fn += float(cc.damping_factor * cc.sqrt_two_youngs) * root_rd_m * vn;
  }
  const float fn_abs = std::fabs(fn);
  FloatPairForces out{-fn * n, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {}};

  const Vec3f vt = relative_velocity - vn * n;
  const float gamma_t = kDamped ? float(cc.damping_factor * cc.sqrt_eight_shear) * root_rd_m : 0.0f;
  Vec3f xi = to_float(history_before_m);
  const float len2_old = norm2(xi);
  const Vec3f projected = xi - dot(xi, n) * n;
  const float len2_new = norm2(projected);
  const Vec3f rescaled = projected * std::sqrt(len2_old / len2_new);
  const Vec3f turned = pick(len2_old <= 0.0f, xi, pick(len2_new > 0.0f, rescaled, projected));
  const Vec3 xi_d = history_before_m + to_double(turned - xi) + dt_s * to_double(vt);
  xi = to_float(xi_d);
  const float kt = 8.0f * float(cc.effective_shear_pa) * sqrt_rd;
  Vec3f ft = -kt * xi - gamma_t * vt;
  const float ft_mag2 = norm2(ft);
  const float ft_max = float(cc.friction) * fn_abs;
  const bool sliding = ft_mag2 > ft_max * ft_max;
  const Vec3f ft_capped = ft * (ft_max / std::sqrt(ft_mag2));
  const Vec3f xi_capped = (-1.0f / kt) * (ft_capped + gamma_t * vt);
  ft = pick(sliding, ft_capped, ft);
  out.force = out.force + ft;
  const Vec3 xi_capped_d = to_double(xi_capped);
  out.history_m = {sliding ? xi_capped_d.x : xi_d.x, sliding ? xi_capped_d.y : xi_d.y,
                   sliding ? xi_capped_d.z : xi_d.z};

  const bool rolling_on = cc.rolling_resistance > 0.0;
  if constexpr (kRolling == RollingModel::constant_torque) {
    const float vr2 = norm2(rolling_velocity);
    const Vec3f f = (float(cc.rolling_resistance) * fn_abs / std::sqrt(vr2)) * rolling_velocity;
    out.torque_only_force = pick(rolling_on & rolling_gate_open & (vr2 > 1e-30f), f, Vec3f{0.0f, 0.0f, 0.0f});
  } else if constexpr (kRolling == RollingModel::cdt) {
    const float w2 = norm2(relative_omega);
    const Vec3f m = (-float(cc.rolling_resistance) * elastic_fn * r_star / std::sqrt(w2)) * relative_omega;
    out.couple = pick(rolling_on & (w2 > 0.0f), m - dot(m, n) * n, Vec3f{0.0f, 0.0f, 0.0f});
  }
  return out;
}

}  // namespace plowshare::dem
