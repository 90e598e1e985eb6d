#pragma once

namespace plowshare::dem {

// Restitution-based damping of the Hertz contact. Both modes produce the same force law,
// F_d = damping_factor * sqrt(S_n m*) * v_n with S_n = 2 E* sqrt(R* delta); they differ only
// in how damping_factor is obtained from the coefficient of restitution e.
//
// In dimensionless form (delta = X x0, t = T x0 / v0) a binary impact obeys
//   X'' = -X^{3/2} - c X^{1/4} X',   c = sqrt(3/2) * damping_factor,
// independent of the impact speed, so a single number c fixes the real restitution.

// DEM-Engine / LIGGGHTS: beta = ln e / sqrt(ln^2 e + pi^2), damping_factor = -2 sqrt(5/6) beta.
double paper_damping_factor(double restitution);

// Damping factor whose Hertz impact rebounds with exactly `restitution` (solved numerically).
double exact_damping_factor(double restitution);

// Real restitution of a binary Hertz impact with the given damping factor (integrates the
// dimensionless equation above; contact ends when the overlap returns to zero).
double hertz_restitution_for_damping(double damping_factor);

}  // namespace plowshare::dem
