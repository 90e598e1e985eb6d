#pragma once
// The batch contact law of TouchingPairs.cpp in single precision from its inputs to its
// results, as DEM-Engine and Chrono::GPU compute their contact forces: the pack fill gives each
// contact in float the unit normal and the overlap (found in double from the positions), the
// difference of the two velocities and of the two spins (taken in double before rounding, so
// that spheres moving together see no rounding gap as relative motion), both spins, the
// tangential history rounded and the age; the fill also puts the history and the age into the
// double packs. The law runs Hertz, the dashpot, Mindlin with its turn and cap, the rolling
// torque and the torques' levers in float, eight contacts to a 256-bit register, adds the
// history's changes in double, and writes its force, torques and history as doubles into the
// double packs, where the sums and the history store read them as from the double law. The age
// is advanced in double there too.
//
// What float costs, measured (tests, docs/dem-engine.md): a pair's torques balance the moment of
// its force to float precision (angular momentum to 3.6e-10 over an oblique impact against
// 7.3e-13 in double); the forces are within a few float roundings of the double law's.
#include <cmath>
#include <cstdint>

#include "Vec3f.h"
#include "dem/PairCoefficients.h"
#include "dem/TouchingPairs.h"

namespace plowshare::dem::single_precision {

// One run of kPack floats per scalar, as the double packs have doubles.
enum Lane : std::size_t {
  kNx, kNy, kNz, kOverlap,      // unit normal from i to j, overlap
  kVx, kVy, kVz,                // velocity of i less that of j
  kWix, kWiy, kWiz, kWjx, kWjy, kWjz,
  kWrx, kWry, kWrz,             // spin of i less that of j
  kTx, kTy, kTz, kAge,          // history in
  kRi, kRj, kMi, kMj,           // only when the spheres differ
  kLaneCount
};
constexpr std::size_t kPack = TouchingPairs::kPack;
constexpr std::size_t kPackFloats = kLaneCount * kPack;

inline Vec3f load(const float* pack, std::size_t field, std::size_t l) {
  return {pack[field * kPack + l], pack[(field + 1) * kPack + l], pack[(field + 2) * kPack + l]};
}
inline void store(double* pack, TouchingPairs::Lane field, std::size_t l, Vec3f v) {
  TouchingPairs::store(pack, field, l, to_double(v));
}

// The same models, line for line, as the double batch law, in float; `packs` holds the results.
template <RollingModel kRolling, bool kDamped, bool kOneCoefficientSet, bool kUniformSpheres>
#if defined(__AVX__) && !defined(__AVX512F__)
__attribute__((target("prefer-vector-width=256")))
#endif
void batch_contact_law(const float* __restrict float_packs, double* __restrict packs,
                       std::size_t pack_count, const std::uint32_t* __restrict pair_index,
                       const PairCoefficients* __restrict table, bool wait_collision_time,
                       double dt_s, UniformSpheres uniform) {
  for (std::size_t pk = 0; pk < pack_count; ++pk) {
    const float* __restrict in = float_packs + pk * kPackFloats;
    double* __restrict out = packs + pk * TouchingPairs::kPackDoubles;
    const std::uint32_t* __restrict pack_pairs = pair_index + pk * kPack;
#pragma GCC ivdep
    for (std::size_t l = 0; l < kPack; ++l) {
      const PairCoefficients& cc = kOneCoefficientSet ? table[0] : table[pack_pairs[l]];
      const float ri = kUniformSpheres ? float(uniform.radius_m) : in[kRi * kPack + l];
      const float rj = kUniformSpheres ? float(uniform.radius_m) : in[kRj * kPack + l];
      const float mi = kUniformSpheres ? float(uniform.mass_kg) : in[kMi * kPack + l];
      const float mj = kUniformSpheres ? float(uniform.mass_kg) : in[kMj * kPack + l];
      const Vec3f n = load(in, kNx, l);
      const float overlap = in[kOverlap * kPack + l];
      const float r_star = ri * rj / (ri + rj);
      const float m_star = mi * mj / (mi + mj);
      const Vec3f lever_i = (ri - 0.5f * overlap) * n;
      const Vec3f lever_j = (-(rj - 0.5f * overlap)) * n;
      const Vec3f spin_i = cross(load(in, kWix, l), lever_i);
      const Vec3f spin_j = cross(load(in, kWjx, l), lever_j);
      const Vec3f relative_velocity = load(in, kVx, l) + spin_i - spin_j;
      const Vec3f rolling_velocity = spin_j - spin_i;
      const Vec3f relative_omega = load(in, kWrx, l);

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
      // The history is carried in double between steps, as the mixed law does: the turn onto
      // the plane is found in float and added as a change, and so is the step's shear, so that
      // increments far below the history's own size still add up. Rounded between steps, it
      // stood heaps lower (1.1 to 3.1 deg on each of four fills; PouredBedTest.cpp).
      const Vec3 xi_before = TouchingPairs::load(out, TouchingPairs::kTx, l);
      Vec3f xi = load(in, kTx, l);  // xi_before, rounded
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
      TouchingPairs::store(out, TouchingPairs::kTx, l,
                           Vec3{sliding ? xi_capped_d.x : xi_d.x, sliding ? xi_capped_d.y : xi_d.y,
                                sliding ? xi_capped_d.z : xi_d.z});

      Vec3f torque_only_force{0.0f, 0.0f, 0.0f};
      Vec3f couple{0.0f, 0.0f, 0.0f};
      const bool rolling_on = cc.rolling_resistance > 0.0;
      if constexpr (kRolling == RollingModel::constant_torque) {
        // The collision-time gate as age > g sqrt(m*) / R*^(1/8): its double form's eighth
        // powers span more decades than float has.
        const float gate = float(cc.rolling_gate_factor);
        const float collision_time = gate * std::sqrt(m_star) / std::sqrt(std::sqrt(std::sqrt(r_star)));
        const bool open = !wait_collision_time | !(gate > 0.0f) | (in[kAge * kPack + l] > collision_time);
        const float vr2 = norm2(rolling_velocity);
        const Vec3f f = (float(cc.rolling_resistance) * fn_abs / std::sqrt(vr2)) * rolling_velocity;
        torque_only_force = pick(rolling_on & open & (vr2 > 1e-30f), f, Vec3f{0.0f, 0.0f, 0.0f});
      } else if constexpr (kRolling == RollingModel::cdt) {
        const float w2 = norm2(relative_omega);
        const Vec3f m = (-float(cc.rolling_resistance) * elastic_fn * r_star / std::sqrt(w2)) * relative_omega;
        couple = pick(rolling_on & (w2 > 0.0f), m - dot(m, n) * n, Vec3f{0.0f, 0.0f, 0.0f});
      }
      out[TouchingPairs::kAge * kPack + l] += dt_s;

      const Vec3f lever_force = force + torque_only_force;
      store(out, TouchingPairs::kFx, l, force);
      store(out, TouchingPairs::kTix, l, cross(lever_i, lever_force) + couple);
      store(out, TouchingPairs::kTjx, l, cross(lever_j, -lever_force) - couple);
    }
  }
}

}  // namespace plowshare::dem::single_precision
