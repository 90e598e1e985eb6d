// Free rotation of a rigid body: the symmetric top's precession in closed form, and the
// conservation laws of the asymmetric top.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/RigidRotation.h"

using namespace plowshare::dem;

TEST(RigidRotation, SymmetricTopPrecessesAtTheEulerRate) {
  // I1 = I2 = 1, I3 = 2: Euler's equations d(pi)/dt = pi x omega turn the body momentum
  // about axis 3 at (1/I1 - 1/I3) pi3 = +0.5 rad/s.
  const Vec3 inertia{1.0, 1.0, 2.0};
  Quaternion q;
  Vec3 pi{0.3, 0.0, 1.0};
  const double dt = 1e-3, T = 10.0;
  for (int k = 0; k < int(T / dt + 0.5); ++k) free_rotation_step(q, pi, inertia, dt);
  const double angle = 0.5 * T;
  EXPECT_NEAR(pi.x, 0.3 * std::cos(angle), 1e-6);
  EXPECT_NEAR(pi.y, 0.3 * std::sin(angle), 1e-6);
  EXPECT_NEAR(pi.z, 1.0, 1e-9);
}

TEST(RigidRotation, AsymmetricTopConservesMomentumAndEnergy) {
  const Vec3 inertia{1.0, 2.0, 3.0};
  Quaternion q = Quaternion::about(Vec3{0.6, 0.0, 0.8}, 0.7);
  Vec3 pi{0.4, 1.1, -0.7};
  const Vec3 L0 = q.rotate(pi);
  auto energy = [&](const Vec3& p) {
    return 0.5 * (p.x * p.x / inertia.x + p.y * p.y / inertia.y + p.z * p.z / inertia.z);
  };
  const double E0 = energy(pi);
  double worst = 0.0;
  for (int k = 0; k < 100000; ++k) {
    free_rotation_step(q, pi, inertia, 1e-3);
    worst = std::max(worst, std::abs(energy(pi) / E0 - 1.0));
  }
  const Vec3 L = q.rotate(pi);
  EXPECT_NEAR(norm(L - L0) / norm(L0), 0.0, 1e-10);  // to round-off
  EXPECT_LT(worst, 1e-5);                             // bounded, no drift
}
