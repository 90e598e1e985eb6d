#pragma once

#include "dem/PairCoefficients.h"

namespace plowshare::dem {

// Normal slot: Hertz, written as the paper's engine does. S_n = 2 E* sqrt(R* delta) is the
// normal stiffness used by the dashpot, k_n = 2/3 S_n the secant stiffness: F = k_n delta.
struct HertzNormal {
  static double stiffness_sn(const PairCoefficients& c, double sqrt_rd) {
    return 2.0 * c.effective_youngs_pa * sqrt_rd;
  }
  static double elastic_force_n(const PairCoefficients& c, double sqrt_rd, double overlap_m) {
    return (2.0 / 3.0) * stiffness_sn(c, sqrt_rd) * overlap_m;
  }
};

}  // namespace plowshare::dem
