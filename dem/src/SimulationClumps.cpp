// Rigid clumps in the engine: insertion, the body integrator and the reduction of member
// forces to the bodies.
//
// Integrator: velocity Verlet for the centre of mass, and for the rotation the symplectic
// splitting of Dullweber, Leimkuhler and McLachlan (RigidRotation.h) between two half kicks of
// the angular momentum: kick (L += dt/2 tau), free rotation over dt as exact rotations about the
// principal axes 1, 2, 3, 2, 1, kick. It is the rotation-matrix form of NO_SQUISH: symplectic and
// time-reversible, so the energy error of a tumbling body stays bounded, and in torque-free
// flight the world angular momentum is conserved to round-off (each sub-step rotates the body
// and its body-frame momentum by opposite angles). The quaternion is renormalised every step.
// A plain omega += dt I^-1 tau update in the world frame would not conserve angular momentum
// of an asymmetric body and lets its energy drift.
//
// Determinism: each body's force is the sum over its members in template order, a fixed order
// that does not depend on the thread partition; bodies are independent of each other, so the
// body loops may run in parallel without changing a bit.
#include <omp.h>

#include <algorithm>

#include "dem/RigidRotation.h"
#include "dem/Simulation.h"

namespace plowshare::dem {
namespace {

// Places body k's members from the body: position (when `reference` is given, also the largest
// squared displacement since the last rebuild), velocity v + omega x r and omega.
double place_members(const BodyStore& b, std::size_t k, const ClumpTemplate& t,
                     const std::vector<std::uint32_t>& index_of_id, ParticleStore& p,
                     const std::vector<Vec3>* reference) {
  const Quaternion q = b.orientation[k];
  const Vec3 x = b.position[k], v = b.velocity[k], w = b.omega(k);
  const std::uint32_t first = b.first_member_id[k];
  double max_d2 = 0.0;
  for (std::size_t m = 0; m < t.members.size(); ++m) {
    const std::uint32_t i = index_of_id[first + m];
    const Vec3 r = q.rotate(t.members[m].centre_m);
    if (reference) {
      // The reference is read before the position is stored: both arrays sit at the same offset
      // within their pages, and a load behind a store to the same page offset waits for it
      // (4K aliasing); read after the store it was half the time of the body loop.
      const Vec3 before = (*reference)[i];
      const Vec3 placed = x + r;
      p.position[i] = placed;
      max_d2 = std::max(max_d2, norm2(placed - before));
    }
    p.velocity[i] = v + cross(w, r);
    p.omega[i] = w;
  }
  return max_d2;
}

// The particles are sorted by cell, so a body's members lie scattered through their arrays and
// each member a body loop touches is a cache miss unless its lines are requested some bodies
// ahead (the body loops were a fifth of a corn starch cell run, most of it waiting on those
// loads). `lines` are the member arrays the loop reads or writes.
constexpr long long kMemberPrefetchBodies = 8;
// Always inlined: GCC finds a function of prefetches alone free of side effects and drops the
// calls to it.
template <std::size_t kArrays>
[[gnu::always_inline]] inline void request_member_lines(const BodyStore& b, long long k, long long nb,
                                 const std::vector<std::uint32_t>& index_of_id,
                                 const Vec3* const (&lines)[kArrays]) {
  const long long ahead = k + kMemberPrefetchBodies;
  if (ahead >= nb) return;
  const std::uint32_t first = b.first_member_id[std::size_t(ahead)];
  const std::uint32_t count = b.member_count[std::size_t(ahead)];
  for (std::uint32_t m = 0; m < count; ++m) {
    const std::uint32_t i = index_of_id[first + m];
    for (const Vec3* a : lines) __builtin_prefetch(a + i, 1, 3);
  }
}

}  // namespace

void Simulation::index_particles() {
  index_of_id_.assign(next_id_, 0);
  const long long n = (long long)particles_.size();
  // Ids are unique: the threads write disjoint entries.
#pragma omp parallel for schedule(static) num_threads(active_threads_)
  for (long long i = 0; i < n; ++i) index_of_id_[particles_.id[std::size_t(i)]] = std::uint32_t(i);
}

ErrorText Simulation::add_clumps(std::span<const ClumpSpec> specs) {
  for (std::size_t k = 0; k < specs.size(); ++k)
    if (auto e = check_clump(specs[k])) return "clump " + std::to_string(k) + ": " + *e;
  for (const ClumpSpec& s : specs) {
    const ClumpTemplate& t = settings_.clump_templates[s.template_index];
    const double rho = materials_.material(s.material).density_kg_m3;
    const double mass = t.mass_kg(rho);
    const Quaternion q = s.orientation.normalized();
    const Vec3 inertia = t.principal_moments_m5 * rho;
    const Vec3 w_body = q.rotate_inverse(s.omega_rad_s);
    const auto b = std::int32_t(bodies_.size());
    bodies_.position.push_back(s.position_m);
    bodies_.velocity.push_back(s.velocity_m_s);
    bodies_.orientation.push_back(q);
    bodies_.body_momentum.push_back({inertia.x * w_body.x, inertia.y * w_body.y, inertia.z * w_body.z});
    bodies_.principal_inertia.push_back(inertia);
    bodies_.force.push_back({});
    bodies_.torque.push_back({});
    bodies_.mass.push_back(mass);
    bodies_.inv_mass.push_back(1.0 / mass);
    bodies_.template_index.push_back(s.template_index);
    bodies_.material.push_back(s.material);
    bodies_.family.push_back(s.family);
    bodies_.first_member_id.push_back(next_id_);
    bodies_.member_count.push_back(std::uint32_t(t.members.size()));
    const Vec3 w = bodies_.omega(std::size_t(b));
    for (const ClumpSphere& m : t.members) {
      const Vec3 r = q.rotate(m.centre_m);
      ParticleSpec ps;
      ps.position_m = s.position_m + r;
      ps.velocity_m_s = s.velocity_m_s + cross(w, r);
      ps.omega_rad_s = w;
      ps.radius_m = m.radius_m;
      ps.material = s.material;
      ps.family = s.family;
      if (m.radius_m > max_radius_m_) {
        max_radius_m_ = m.radius_m;
        if (!(settings_.skin_m > 0.0)) skin_m_ = std::max(skin_m_, 0.5 * max_radius_m_);
      }
      index_of_id_.push_back(std::uint32_t(particles_.size()));
      particles_.push_back_member(ps, b, mass, next_id_++);
      reference_position_.push_back(ps.position_m);
    }
  }
  rebuild_requested_ = true;
  return std::nullopt;
}

double Simulation::kick_drift_bodies(double h, double dt) {
  BodyStore& b = bodies_;
  const Vec3 g = settings_.gravity_m_s2;
  const auto& templates = settings_.clump_templates;
  const long long nb = (long long)b.size();
  double max_d2 = 0.0;
  const Vec3* const lines[] = {particles_.position.data(), reference_position_.data(),
                               particles_.velocity.data(), particles_.omega.data()};
#pragma omp parallel for schedule(static) num_threads(active_threads_) reduction(max : max_d2)
  for (long long k = 0; k < nb; ++k) {
    request_member_lines(b, k, nb, index_of_id_, lines);
    b.velocity[k] += h * (b.force[k] * b.inv_mass[k] + g);
    b.body_momentum[k] += h * b.orientation[k].rotate_inverse(b.torque[k]);
    b.position[k] += dt * b.velocity[k];
    free_rotation_step(b.orientation[k], b.body_momentum[k], b.principal_inertia[k], dt);
    max_d2 = std::max(max_d2, place_members(b, std::size_t(k), templates[b.template_index[k]],
                                            index_of_id_, particles_, &reference_position_));
  }
  return max_d2;
}

void Simulation::kick_bodies(double h) {
  BodyStore& b = bodies_;
  const Vec3 g = settings_.gravity_m_s2;
  const auto& templates = settings_.clump_templates;
  const long long nb = (long long)b.size();
  const Vec3* const lines[] = {particles_.velocity.data(), particles_.omega.data()};
#pragma omp parallel for schedule(static) num_threads(active_threads_)
  for (long long k = 0; k < nb; ++k) {
    request_member_lines(b, k, nb, index_of_id_, lines);
    b.velocity[k] += h * (b.force[k] * b.inv_mass[k] + g);
    b.body_momentum[k] += h * b.orientation[k].rotate_inverse(b.torque[k]);
    place_members(b, std::size_t(k), templates[b.template_index[k]], index_of_id_, particles_, nullptr);
  }
}

void Simulation::reduce_body_forces() {
  BodyStore& b = bodies_;
  const ParticleStore& p = particles_;
  const long long nb = (long long)b.size();
  const Vec3* const lines[] = {p.force.data(), p.torque.data(), p.position.data()};
#pragma omp parallel for schedule(static) num_threads(active_threads_)
  for (long long k = 0; k < nb; ++k) {
    request_member_lines(b, k, nb, index_of_id_, lines);
    const Vec3 x = b.position[k];
    const std::uint32_t first = b.first_member_id[k];
    Vec3 f{}, t{};
    // Torque about the centre of mass: each member's force at its centre plus its torque about
    // its centre (which holds lever x force for every contact of that member).
    for (std::uint32_t m = 0; m < b.member_count[k]; ++m) {
      const std::uint32_t i = index_of_id_[first + m];
      f += p.force[i];
      t += cross(p.position[i] - x, p.force[i]) + p.torque[i];
    }
    b.force[k] = f;
    b.torque[k] = t;
  }
}

}  // namespace plowshare::dem
