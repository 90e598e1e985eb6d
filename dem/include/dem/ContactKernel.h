#pragma once

#include <cmath>

#include "dem/ContactGeometry.h"
#include "dem/ContactModelSettings.h"
#include "dem/HertzNormal.h"
#include "dem/MindlinTangential.h"
#include "dem/PairCoefficients.h"
#include "dem/RestitutionDashpot.h"
#include "dem/RollingResistance.h"

namespace plowshare::dem {

// The contact law, written once for every pair type: it composes the slot functions. Stateless:
// per-contact history comes in and goes out through `state`. Slots are switched by enum (no
// virtual calls); the branches are the same for every contact of a run, so they predict well.
// With `ledger` the output also says where the power taken from the relative motion goes.
[[gnu::always_inline]] inline ContactOutput evaluate_contact(const ContactGeometry& g,
                                                             const PairCoefficients& c,
                                                             const ContactModelSettings& m,
                                                             ContactState& state, double dt_s,
                                                             bool ledger = false) {
  ContactOutput out;
  if (m.normal == NormalModel::none) return out;
  const Vec3& n = g.normal;
  const double sqrt_rd = std::sqrt(g.effective_radius_m * g.overlap_m);
  const double vn = dot(g.relative_velocity, n);  // > 0 while approaching
  const double elastic_fn = HertzNormal::elastic_force_n(c, sqrt_rd, g.overlap_m);
  double fn = elastic_fn;
  const bool damped = m.damping != DampingModel::none;
  const double root_rd_m = damped ? std::sqrt(sqrt_rd * g.effective_mass_kg) : 0.0;
  if (damped) {
    const double damping_fn = RestitutionDashpot::normal_coefficient(c, root_rd_m) * vn;
    fn += damping_fn;
    if (ledger) out.absorbed.normal_damping_w = damping_fn * vn;
  }
  // No clamp: the force may turn slightly attractive at the end of an impact, as in the
  // paper's engine and LIGGGHTS (without limitForce).
  out.normal_force_n = fn;
  out.force_on_i = -fn * n;
  const double fn_abs = std::fabs(fn);

  if (m.tangential == TangentialModel::mindlin) {
    const Vec3 vt = g.relative_velocity - vn * n;
    const double gamma_t = damped ? RestitutionDashpot::tangential_coefficient(c, root_rd_m) : 0.0;
    const Vec3 ft = MindlinTangential::force(c, sqrt_rd, gamma_t, fn_abs, n, vt, dt_s,
                                             state.tangential_m);
    out.force_on_i += ft;
    if (ledger) out.absorbed.tangential_w = -dot(ft, vt);
  }
  if (c.rolling_resistance > 0.0) {
    if (m.rolling == RollingModel::constant_torque)
      out.torque_only_force_on_i = ConstantTorqueRolling::torque_only_force(
          c, m.constant_torque, fn_abs, state.age_s, g.effective_radius_m, g.effective_mass_kg,
          g.rolling_velocity);
    else if (m.rolling == RollingModel::epsd)
      out.couple_on_i = EpsdRolling::couple(c, m.epsd, sqrt_rd, fn_abs, g.effective_radius_m, n,
                                            g.relative_omega, dt_s, state.rolling_nm);
    else if (m.rolling == RollingModel::cdt)
      out.couple_on_i = CdtRolling::couple(c, elastic_fn, n, g.cdt_spin, g.effective_radius_m);
    // On the bodies, the torque-only force has the power -f . rolling_velocity and the couple
    // c . relative_omega (lever x f . omega_i - lever_j x f . omega_j, written at the contact).
    if (ledger)
      out.absorbed.rolling_w = dot(out.torque_only_force_on_i, g.rolling_velocity) -
                               dot(out.couple_on_i, g.relative_omega);
  }
  state.age_s += dt_s;
  return out;
}

}  // namespace plowshare::dem
