#include "dem/RestitutionDamping.h"

#include <cmath>
#include <numbers>

namespace plowshare::dem {

double paper_damping_factor(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double ln_e = std::log(restitution);
  const double beta = ln_e / std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
  return -2.0 * std::sqrt(5.0 / 6.0) * beta;
}

double hertz_restitution_for_damping(double damping_factor) {
  const double c = std::sqrt(1.5) * damping_factor;
  auto accel = [c](double x, double v) {
    const double xp = x > 0.0 ? x : 0.0;
    return -xp * std::sqrt(xp) - c * std::sqrt(std::sqrt(xp)) * v;
  };
  // The undamped contact lasts about 3.2 dimensionless units; RK4 at 1e-4 gives far better
  // than 1e-6 relative accuracy on the rebound speed.
  const double h = 1e-4;
  double x = 0.0;
  double v = 1.0;
  for (int i = 0; i < 2000000; ++i) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn <= 0.0 && i > 0) {
      // Linear interpolation of the speed at the exact crossing.
      const double f = x / (x - xn);
      return -(v + f * (vn - v));
    }
    x = xn;
    v = vn;
    if (v <= 0.0 && x <= 0.0) return 0.0;
  }
  return 0.0;  // heavily over-damped: never separates
}

double exact_damping_factor(double restitution) {
  if (restitution >= 1.0) return 0.0;
  // e(c) decreases monotonically; bisection in the damping factor.
  double lo = 0.0;
  double hi = 1.0;
  while (hertz_restitution_for_damping(hi) > restitution && hi < 1e3) hi *= 2.0;
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (hertz_restitution_for_damping(mid) > restitution)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace plowshare::dem
