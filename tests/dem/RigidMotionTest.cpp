// Prescribed mesh motion: ramps integrated exactly, phases composed, a servo that settles on
// its target force.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/RigidMotion.h"

using namespace plowshare::dem;

namespace {
MotionPhase shaft() {
  MotionPhase p;
  p.kind = MotionPhase::Kind::rotation;
  p.direction = {0, 1, 0};
  p.ramp_time_s = 2.0;
  p.final_speed = 18.8496;
  return p;
}
}  // namespace

TEST(RigidMotion, ShaftRampIsIntegratedExactly) {
  auto m = RigidMotion::create({shaft()});
  ASSERT_TRUE(m) << m.error();
  const double dt = 1e-4;
  const int steps = 30000;  // 3 s: 2 s ramp, 1 s at speed
  for (int k = 0; k < steps; ++k) m->advance(k * dt, dt);
  const double angle = 0.5 * 9.4248 * 4.0 + 18.8496 * 1.0;
  const Vec3 x = m->pose().apply({1.0, 0.0, 0.0});
  // Positive rotation about +y takes +x towards -z.
  EXPECT_NEAR(x.x, std::cos(angle), 1e-9);
  EXPECT_NEAR(x.z, -std::sin(angle), 1e-9);
  EXPECT_NEAR(m->angular_velocity(1.0).y, 9.4248, 1e-12);
  const Vec3 v = m->velocity_at({0.25, 0.0, 0.0}, 3.0);
  EXPECT_NEAR(v.z, -18.8496 * 0.25, 1e-12);
}

TEST(RigidMotion, PressThenTurnComposes) {
  MotionPhase press;
  press.kind = MotionPhase::Kind::translation;
  press.direction = {0, 0, -1};
  press.final_speed = 0.01;
  press.end_time_s = 2.0;
  MotionPhase turn;
  turn.kind = MotionPhase::Kind::rotation;
  turn.direction = {0, 0, 1};
  turn.axis_point_m = {0.1, 0.0, 0.0};
  turn.final_speed = std::numbers::pi / 4;  // a quarter turn in 2 s
  turn.start_time_s = 2.0;
  turn.end_time_s = 4.0;
  auto m = RigidMotion::create({press, turn});
  ASSERT_TRUE(m) << m.error();
  for (int k = 0; k < 5000; ++k) m->advance(k * 1e-3, 1e-3);
  const Vec3 x = m->pose().apply({0.2, 0.0, 0.05});
  EXPECT_NEAR(x.z, 0.05 - 0.02, 1e-12);  // pressed 2 s at 10 mm/s, then only turned
  EXPECT_NEAR(x.x, 0.1, 1e-12);          // a quarter turn about the axis through x = 0.1
  EXPECT_NEAR(x.y, 0.1, 1e-12);
  EXPECT_NEAR(norm(m->velocity_at(x, 4.5)), 0.0, 1e-15);  // both phases over
}

TEST(RigidMotion, ServoSettlesOnItsTargetForce) {
  // A lid pressing on a bed modelled as a spring of 2e4 N/m that it meets at z = 0.
  MotionPhase servo;
  servo.kind = MotionPhase::Kind::servo;
  servo.direction = {0, 0, -1};
  servo.target_force_n = 50.0;
  servo.max_speed_m_s = 0.02;
  servo.gain_m_s_per_n = 1e-3;
  auto m = RigidMotion::create({servo});
  ASSERT_TRUE(m) << m.error();
  const double k = 2e4, dt = 1e-4;
  double force = 0.0, peak = 0.0;
  const Vec3 start{0.0, 0.0, 0.01};
  for (int s = 0; s < 40000; ++s) {
    m->advance(s * dt, dt, force);
    const double z = m->pose().apply(start).z;
    force = z < 0.0 ? -k * z : 0.0;
    peak = std::max(peak, force);
  }
  EXPECT_NEAR(force, 50.0, 0.5);
  EXPECT_LT(peak, 1.05 * 50.0);
  EXPECT_NEAR(m->servo_speed_m_s(), 0.0, 1e-3);
  MotionPhase bad = servo;
  bad.gain_m_s_per_n = 0.0;
  EXPECT_FALSE(RigidMotion::create({bad}));
}
