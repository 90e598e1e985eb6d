#pragma once
// Free rotation of a rigid body over one step, by the symplectic splitting of Dullweber,
// Leimkuhler and McLachlan (J. Chem. Phys. 107, 1997): exact rotations about the principal
// axes in the order 1, 2, 3, 2, 1 with half, half, full, half, half steps. Each sub-step
// rotates the orientation by theta about a body axis and the body angular momentum by -theta,
// so the world angular momentum is conserved to round-off and the energy error stays bounded.
// Torques enter as kicks of the world angular momentum around this step.
#include "dem/Quaternion.h"

namespace plowshare::dem {

// q: body -> world; body_momentum: angular momentum in the principal body frame;
// principal_moments: (I1, I2, I3) > 0.
void free_rotation_step(Quaternion& q, Vec3& body_momentum, const Vec3& principal_moments,
                        double dt_s);

}  // namespace plowshare::dem
