#include "dem/RigidMotion.h"

#include <algorithm>
#include <cmath>

namespace plowshare::dem {
namespace {

Vec3 unit(const Vec3& v) { return v * (1.0 / norm(v)); }

// Part of [a, b] inside [lo, hi].
std::pair<double, double> clip(double a, double b, double lo, double hi) {
  return {std::clamp(a, lo, hi), std::clamp(b, lo, hi)};
}

}  // namespace

ErrorText MotionPhase::validate() const {
  if (!(norm(direction) > 0.0)) return std::string("motion phase direction must be non-zero");
  if (!(end_time_s > start_time_s)) return std::string("motion phase must end after it starts");
  if (kind == Kind::servo) {
    if (!(gain_m_s_per_n > 0.0)) return std::string("servo gain must be > 0");
    if (!(max_speed_m_s > 0.0)) return std::string("servo maximum speed must be > 0");
    if (!std::isfinite(target_force_n)) return std::string("servo target force must be finite");
  } else {
    if (!(ramp_time_s >= 0.0)) return std::string("motion ramp time must be >= 0");
    if (!std::isfinite(final_speed)) return std::string("motion speed must be finite");
  }
  return std::nullopt;
}

double MotionPhase::speed_at(double t_s) const {
  if (t_s < start_time_s || t_s >= end_time_s) return 0.0;
  const double t = t_s - start_time_s;
  return t < ramp_time_s ? final_speed * t / ramp_time_s : final_speed;
}

double MotionPhase::travel_until(double t_s) const {
  const double t = std::min(t_s, end_time_s) - start_time_s;
  if (t <= 0.0) return 0.0;
  if (t < ramp_time_s) return 0.5 * final_speed * t * t / ramp_time_s;
  return final_speed * (t - 0.5 * ramp_time_s);
}

Result<RigidMotion> RigidMotion::create(std::vector<MotionPhase> phases) {
  for (std::size_t i = 0; i < phases.size(); ++i) {
    if (auto e = phases[i].validate()) {
      return Result<RigidMotion>::failure("motion phase " + std::to_string(i) + ": " + *e);
    }
    phases[i].direction = unit(phases[i].direction);
  }
  RigidMotion m;
  m.phases_ = std::move(phases);
  return m;
}

void RigidMotion::advance(double t, double dt, double measured_force_n) {
  for (const auto& p : phases_) {
    const auto [a, b] = clip(t, t + dt, p.start_time_s, p.end_time_s);
    if (b <= a) continue;
    switch (p.kind) {
      case MotionPhase::Kind::rotation: {
        const double angle = p.travel_until(b) - p.travel_until(a);
        const Quaternion q = Quaternion::about(p.direction, angle);
        pose_.rotation = (q * pose_.rotation).normalized();
        pose_.translation = q.rotate(pose_.translation - p.axis_point_m) + p.axis_point_m;
        break;
      }
      case MotionPhase::Kind::translation:
        pose_.translation += p.direction * (p.travel_until(b) - p.travel_until(a));
        break;
      case MotionPhase::Kind::servo:
        servo_speed_ = std::clamp(p.gain_m_s_per_n * (p.target_force_n - measured_force_n),
                                  -p.max_speed_m_s, p.max_speed_m_s);
        pose_.translation += p.direction * (servo_speed_ * (b - a));
        break;
    }
  }
}

Vec3 RigidMotion::angular_velocity(double t) const {
  Vec3 w{};
  for (const auto& p : phases_) {
    if (p.kind == MotionPhase::Kind::rotation) w += p.direction * p.speed_at(t);
  }
  return w;
}

double RigidMotion::rotation_angle_rad(double t) const {
  double a = 0.0;
  for (const auto& p : phases_)
    if (p.kind == MotionPhase::Kind::rotation) a += p.travel_until(t);
  return a;
}

Vec3 RigidMotion::velocity_at(const Vec3& world, double t) const {
  Vec3 v{};
  for (const auto& p : phases_) {
    switch (p.kind) {
      case MotionPhase::Kind::rotation:
        v += cross(p.direction * p.speed_at(t), world - p.axis_point_m);
        break;
      case MotionPhase::Kind::translation:
        v += p.direction * p.speed_at(t);
        break;
      case MotionPhase::Kind::servo:
        if (t >= p.start_time_s && t < p.end_time_s) v += p.direction * servo_speed_;
        break;
    }
  }
  return v;
}

}  // namespace plowshare::dem
