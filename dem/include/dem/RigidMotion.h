#pragma once
// Prescribed rigid motion of a mesh wall, phase by phase: rotations about a fixed world axis
// and translations along a fixed world direction, each with a speed that ramps linearly from
// zero and then stays constant (the paper's shaft and chopper, a shear-cell lid pressing
// down), phases running one after another or at the same time (a lid pressing, then turning
// while it holds its load), and a servo phase that moves along its direction until a target
// force is reached and then holds it. Prescribed phases are integrated exactly over each step
// (the travelled angle or distance is the ramp's integral), so there is no drift.
#include <limits>
#include <vector>

#include "dem/Quaternion.h"
#include "dem/Result.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

struct MotionPhase {
  enum class Kind { rotation, translation, servo };
  Kind kind = Kind::rotation;
  double start_time_s = 0.0;
  double end_time_s = std::numeric_limits<double>::infinity();
  Vec3 axis_point_m;            // rotation: a point on the axis (world frame)
  Vec3 direction{0.0, 0.0, 1.0};  // rotation axis, translation or servo push direction
  double ramp_time_s = 0.0;     // rotation and translation: time to reach the final speed
  double final_speed = 0.0;     // rad/s (rotation) or m/s (translation)
  // servo: speed = clamp(gain (target - measured), -max, max) along direction, where
  // measured is the reaction force of the particles along -direction (what a load cell reads).
  double target_force_n = 0.0;
  double gain_m_s_per_n = 0.0;
  double max_speed_m_s = 0.0;

  ErrorText validate() const;
  // Speed of a rotation or translation phase at time t, and its integral from start to t.
  double speed_at(double t_s) const;
  double travel_until(double t_s) const;
};

// World pose: x_world = rotation.rotate(x_rest) + translation.
struct RigidPose {
  Quaternion rotation;
  Vec3 translation;
  Vec3 apply(const Vec3& rest) const { return rotation.rotate(rest) + translation; }
  Vec3 to_rest(const Vec3& world) const { return rotation.rotate_inverse(world - translation); }
};

class RigidMotion {
 public:
  static Result<RigidMotion> create(std::vector<MotionPhase> phases);

  // Moves the pose from t to t + dt. measured_force_n: the particles' reaction along each
  // servo phase's -direction (one value is enough: servo phases share it).
  void advance(double t_s, double dt_s, double measured_force_n = 0.0);

  const RigidPose& pose() const { return pose_; }
  // Velocity of the material point now at `world` and the angular velocity, at time t (for the
  // contact law's relative velocity), from the phases active at t.
  Vec3 velocity_at(const Vec3& world, double t_s) const;
  Vec3 angular_velocity(double t_s) const;
  // Current servo speed (m/s): what the servo commanded for the last step.
  double servo_speed_m_s() const { return servo_speed_; }
  // Sum of the rotation phases' travelled angles until t (rad), for output.
  double rotation_angle_rad(double t_s) const;
  // Checkpoint support: the whole dynamic state is the pose and the servo speed.
  void restore(const RigidPose& pose, double servo_speed_m_s) {
    pose_ = pose;
    servo_speed_ = servo_speed_m_s;
  }
  const std::vector<MotionPhase>& phases() const { return phases_; }

 private:
  std::vector<MotionPhase> phases_;
  RigidPose pose_;
  double servo_speed_ = 0.0;
};

}  // namespace plowshare::dem
