#pragma once
// The batch contact law of TouchingPairs.cpp with its forces in single precision: what a pair
// needs to stay exact is in double (the distance, overlap and normal from the positions, the
// torques' levers, so that the pair's torques balance the moment of its force to double
// precision, the differences of velocities and spins before rounding, the tangential history
// between steps, the contact's age, and every sum into the particles); the force law between them
// (Hertz, the dashpot, the Mindlin spring, its history turned onto the plane and capped, the
// rolling torque) runs in float: a pack's eight contacts fill one 256-bit register, where their
// doubles need two.
// DEM-Engine and Chrono::GPU compute their contact forces in float likewise.
//
// On the Zen 1 machine of 2026-12-21 the double law was 37 % of the box bench's time; this one
// took about 0.6 of its time in a first version (docs/dem-engine.md). Tested against the double law and against
// theory: BatchKernelThreaded.ReducedPrecision*, HertzImpact.ReducedPrecision*, the oblique impact's
// momenta and the elastic bed's energy.
#include <cmath>
#include <cstdint>

#include "Vec3f.h"
#include "dem/PairCoefficients.h"
#include "dem/RollingResistance.h"
#include "dem/TouchingPairs.h"

namespace plowshare::dem::mixed_precision {

constexpr std::size_t kPack = TouchingPairs::kPack;
constexpr std::size_t kPackDoubles = TouchingPairs::kPackDoubles;

inline Vec3 load(const double* pack, std::size_t field, std::size_t l) {
  return TouchingPairs::load(pack, field, l);
}
inline void store(double* pack, std::size_t field, std::size_t l, const Vec3& v) {
  TouchingPairs::store(pack, field, l, v);
}

// The arguments and packs of batch_contact_law; the same models, line for line, in the
// precision said above.
template <RollingModel kRolling, bool kDamped, bool kOneCoefficientSet, bool kUniformSpheres>
#if defined(__AVX__) && !defined(__AVX512F__)
__attribute__((target("prefer-vector-width=256")))
#endif
void batch_contact_law(double* __restrict packs, std::size_t pack_count,
                       const std::uint32_t* __restrict pair_index,
                       const PairCoefficients* __restrict table, bool wait_collision_time,
                       double dt_s, UniformSpheres uniform) {
  using enum TouchingPairs::Lane;
  for (std::size_t pk = 0; pk < pack_count; ++pk) {
    double* __restrict pack = packs + pk * kPackDoubles;
    const std::uint32_t* __restrict pack_pairs = pair_index + pk * kPack;
#pragma GCC ivdep
    for (std::size_t l = 0; l < kPack; ++l) {
      const PairCoefficients& cc = kOneCoefficientSet ? table[0] : table[pack_pairs[l]];
      // Geometry in double, as the double law has it.
      const Vec3 d = load(pack, kDx, l);
      const double ri = kUniformSpheres ? uniform.radius_m : pack[kRi * kPack + l];
      const double rj = kUniformSpheres ? uniform.radius_m : pack[kRj * kPack + l];
      const double mi = kUniformSpheres ? uniform.mass_kg : pack[kMi * kPack + l];
      const double mj = kUniformSpheres ? uniform.mass_kg : pack[kMj * kPack + l];
      const double dist = std::sqrt(dem::norm2(d));
      const Vec3 n_d = d * (1.0 / dist);
      const double overlap_d = (ri + rj) - dist;
      const Vec3 lever_i_d = (ri - 0.5 * overlap_d) * n_d;
      const Vec3 lever_j_d = (-(rj - 0.5 * overlap_d)) * n_d;

      // The law in float.
      const Vec3f n = to_float(n_d);
      const float overlap = float(overlap_d);
      const float r_star = float(ri * rj / (ri + rj));
      const float m_star = float(mi * mj / (mi + mj));
      const Vec3f lever_i = to_float(lever_i_d);
      const Vec3f lever_j = to_float(lever_j_d);
      // Differences of nearly equal values are taken in double before rounding, so that spheres
      // moving or turning together do not see a rounding gap as relative motion.
      const Vec3 wi_d = load(pack, kWix, l), wj_d = load(pack, kWjx, l);
      const Vec3f wi = to_float(wi_d);
      const Vec3f wj = to_float(wj_d);
      const Vec3f spin_i = cross(wi, lever_i);
      const Vec3f spin_j = cross(wj, lever_j);
      const Vec3f relative_velocity = to_float(load(pack, kVix, l) - load(pack, kVjx, l)) + spin_i - spin_j;
      const Vec3f rolling_velocity = spin_j - spin_i;
      const Vec3f relative_omega = to_float(wi_d - wj_d);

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
      Vec3f force = -fn * n;

      const Vec3f vt = relative_velocity - vn * n;
      const float gamma_t = kDamped ? float(cc.damping_factor * cc.sqrt_eight_shear) * root_rd_m : 0.0f;
      // The history is carried in double: the turn onto the plane is found in float and added as
      // a change, and so is the step's shear, so that increments far below the history's own
      // size (slow creep under a steady load) still add up.
      const Vec3 xi_before = load(pack, kTx, l);
      Vec3f xi = to_float(xi_before);
      const float len2_old = norm2(xi);
      const Vec3f projected = xi - dot(xi, n) * n;
      const float len2_new = norm2(projected);
      const Vec3f rescaled = projected * std::sqrt(len2_old / len2_new);
      const Vec3f turned = pick(len2_old <= 0.0f, xi, pick(len2_new > 0.0f, rescaled, projected));
      const Vec3 xi_d = xi_before + to_double(turned - xi) + dt_s * to_double(vt);
      xi = to_float(xi_d);
      const float kt = 8.0f * float(cc.effective_shear_pa) * sqrt_rd;
      Vec3f ft = -kt * xi - gamma_t * vt;
      const float ft_mag2 = norm2(ft);
      const float ft_max = float(cc.friction) * fn_abs;
      const bool sliding = ft_mag2 > ft_max * ft_max;
      const Vec3f ft_capped = ft * (ft_max / std::sqrt(ft_mag2));
      const Vec3f xi_capped = (-1.0f / kt) * (ft_capped + gamma_t * vt);
      ft = pick(sliding, ft_capped, ft);
      force = force + ft;
      const Vec3 xi_capped_d = to_double(xi_capped);
      store(pack, kTx, l, Vec3{sliding ? xi_capped_d.x : xi_d.x, sliding ? xi_capped_d.y : xi_d.y,
                               sliding ? xi_capped_d.z : xi_d.z});

      Vec3f torque_only_force{0.0f, 0.0f, 0.0f};
      Vec3f couple{0.0f, 0.0f, 0.0f};
      const bool rolling_on = cc.rolling_resistance > 0.0;
      const double age = pack[kAge * kPack + l];
      if constexpr (kRolling == RollingModel::constant_torque) {
        // The gate in double: age^8 R* against gate^8 m*^4 spans too many decades for float.
        const bool open = !wait_collision_time | !(cc.rolling_gate_factor > 0.0) |
                          ConstantTorqueRolling::past_collision_time(cc, age, ri * rj / (ri + rj),
                                                                     mi * mj / (mi + mj));
        const float vr2 = norm2(rolling_velocity);
        const Vec3f f = (float(cc.rolling_resistance) * fn_abs / std::sqrt(vr2)) * rolling_velocity;
        torque_only_force = pick(rolling_on & open & (vr2 > 1e-30f), f, Vec3f{0.0f, 0.0f, 0.0f});
      } else if constexpr (kRolling == RollingModel::cdt) {
        const float w2 = norm2(relative_omega);
        const Vec3f m = (-float(cc.rolling_resistance) * elastic_fn * r_star / std::sqrt(w2)) * relative_omega;
        couple = pick(rolling_on & (w2 > 0.0f), m - dot(m, n) * n, Vec3f{0.0f, 0.0f, 0.0f});
      }
      pack[kAge * kPack + l] = age + dt_s;

      // Back to double for the torques about each centre.
      const Vec3 lever_force = to_double(force + torque_only_force);
      const Vec3 couple_d = to_double(couple);
      store(pack, kFx, l, to_double(force));
      store(pack, kTix, l, dem::cross(lever_i_d, lever_force) + couple_d);
      store(pack, kTjx, l, dem::cross(lever_j_d, -lever_force) - couple_d);
    }
  }
}

}  // namespace plowshare::dem::mixed_precision
