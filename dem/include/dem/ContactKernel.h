#pragma once

#include <cmath>

#include "dem/ContactGeometry.h"
#include "dem/ContactModelSettings.h"
#include "dem/PairCoefficients.h"

namespace plowshare::dem {

// The contact law, written once for every pair type. Stateless: per-contact history comes in
// and goes out through `state`. Slots are switched by enum (no virtual calls); the branches are
// the same for every contact of a run, so they predict perfectly.
[[gnu::always_inline]] inline ContactOutput evaluate_contact(const ContactGeometry& g, const PairCoefficients& c,
                                      const ContactModelSettings& m, ContactState& state,
                                      double dt_s) {
  ContactOutput out;
  if (m.normal == NormalModel::none) return out;
  const Vec3& n = g.normal;
  const double sqrt_rd = std::sqrt(g.effective_radius_m * g.overlap_m);
  const double sn = 2.0 * c.effective_youngs_pa * sqrt_rd;
  const double kn = (2.0 / 3.0) * sn;
  const double vn = dot(g.relative_velocity, n);  // > 0 while approaching
  double fn = kn * g.overlap_m;
  // sqrt(sqrt(R* delta) m*), shared by the normal and tangential dashpots.
  const double root_rd_m = m.damping != DampingModel::none
                               ? std::sqrt(sqrt_rd * g.effective_mass_kg)
                               : 0.0;
  if (m.damping != DampingModel::none)
    fn += c.damping_factor * c.sqrt_two_youngs * root_rd_m * vn;
  out.normal_force_n = fn;
  out.force_on_i = -fn * n;
  const double fn_abs = std::fabs(fn);

  if (m.tangential == TangentialModel::mindlin) {
    const Vec3 vt = g.relative_velocity - vn * n;
    Vec3& xi = state.tangential_m;
    // Rotate the stored displacement onto the current contact plane, keeping its length.
    const double len2_old = norm2(xi);
    if (len2_old > 0.0) {
      xi -= dot(xi, n) * n;
      const double len2_new = norm2(xi);
      if (len2_new > 0.0) xi *= std::sqrt(len2_old / len2_new);
    }
    xi += dt_s * vt;
    const double kt = 8.0 * c.effective_shear_pa * sqrt_rd;
    const double gt = c.damping_factor * c.sqrt_eight_shear * root_rd_m;
    Vec3 ft = -kt * xi - gt * vt;
    const double ft_mag2 = norm2(ft);
    const double ft_max = c.friction * fn_abs;
    if (ft_mag2 > ft_max * ft_max) {
      // Sliding: cap at Coulomb and rescale the history to the capped force.
      ft *= ft_max / std::sqrt(ft_mag2);
      xi = (-1.0 / kt) * (ft + gt * vt);
    }
    out.force_on_i += ft;
  }

  if (m.rolling == RollingModel::constant_torque && c.rolling_resistance > 0.0) {
    bool active = true;
    if (m.constant_torque.wait_collision_time && c.rolling_gate_factor > 0.0) {
      // age > gate sqrt(m*) / R*^{1/4}, squared twice to avoid roots.
      const double a2 = state.age_s * state.age_s;
      const double g2 = c.rolling_gate_factor * c.rolling_gate_factor;
      active = a2 * a2 * g.effective_radius_m >
               g2 * g2 * g.effective_mass_kg * g.effective_mass_kg;
    }
    const double vr2 = norm2(g.rolling_velocity);
    if (active && vr2 > 1e-30) {
      out.torque_only_force_on_i =
          (c.rolling_resistance * fn_abs / std::sqrt(vr2)) * g.rolling_velocity;
    }
  } else if (m.rolling == RollingModel::epsd && c.rolling_resistance > 0.0) {
    Vec3& mr = state.rolling_nm;
    const double len2_old = norm2(mr);
    if (len2_old > 0.0) {
      mr -= dot(mr, n) * n;
      const double len2_new = norm2(mr);
      if (len2_new > 0.0) mr *= std::sqrt(len2_old / len2_new);
    }
    const Vec3 wr = g.relative_omega - dot(g.relative_omega, n) * n;
    const double r = g.effective_radius_m;
    const double kr = m.epsd.stiffness_factor * 8.0 * c.effective_shear_pa * sqrt_rd * r * r;
    mr -= (kr * dt_s) * wr;
    const double m_max = c.rolling_resistance * r * fn_abs;
    const double m2 = norm2(mr);
    if (m2 > m_max * m_max) mr *= m_max / std::sqrt(m2);
    out.couple_on_i = mr;
  }
  state.age_s += dt_s;
  return out;
}

}  // namespace plowshare::dem
