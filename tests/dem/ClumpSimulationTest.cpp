// Rigid clumps in the contact loop, checked against analytic results: a one-sphere clump is
// the sphere, the body carries the union's mass and inertia, a grain at rest stays at rest, a
// tumbling body keeps its angular momentum and energy in flight and loses energy only in
// contact, a torque-free asymmetric top precesses at Euler's rate, and contacts between
// clumps, spheres and meshes conserve momentum through the reduction to the bodies.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "DemTestSupport.h"

namespace plowshare::dem {
namespace {

using test::sphere;
using test::test_material;

constexpr double kPi = std::numbers::pi;

ClumpTemplate make_template(std::vector<ClumpSphere> s, int cells = 160) {
  auto t = make_clump_template("test", std::move(s), cells);
  EXPECT_TRUE(t) << t.error();
  return t.value();
}

ClumpTemplate grain() {
  auto t = corn_starch_clump(4e-3);
  EXPECT_TRUE(t) << t.error();
  return t.value();
}

// Three unequal spheres: an asymmetric top (I1 < I2 < I3 well apart).
ClumpTemplate asymmetric_top() {
  return make_template({{{0, 0, 0}, 1e-3}, {{1.4e-3, 0, 0}, 0.8e-3}, {{0, 1.1e-3, 0}, 0.6e-3}});
}

ClumpSpec clump_at(Vec3 x, Quaternion q = {}, Vec3 v = {}, Vec3 w = {}, unsigned tmpl = 0) {
  ClumpSpec c;
  c.template_index = tmpl;
  c.position_m = x;
  c.orientation = q;
  c.velocity_m_s = v;
  c.omega_rad_s = w;
  return c;
}

// Height of the centre of mass at which the lowest member just touches z = 0.
double touching_height(const ClumpTemplate& t, const Quaternion& q) {
  double low = 1e300;
  for (const auto& m : t.members) low = std::min(low, q.rotate(m.centre_m).z - m.radius_m);
  return -low;
}

Vec3 body_angular_momentum(const Simulation& sim, const Vec3& about) {
  const BodyStore& b = sim.bodies();
  Vec3 l{};
  for (std::size_t k = 0; k < b.size(); ++k)
    l += b.angular_momentum(k) + b.mass[k] * cross(b.position[k] - about, b.velocity[k]);
  const ParticleStore& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] >= 0) continue;
    l += p.mass[i] * cross(p.position[i] - about, p.velocity[i]) + (1.0 / p.inv_inertia[i]) * p.omega[i];
  }
  return l;
}

Vec3 linear_momentum(const Simulation& sim) {
  const BodyStore& b = sim.bodies();
  Vec3 m{};
  for (std::size_t k = 0; k < b.size(); ++k) m += b.mass[k] * b.velocity[k];
  const ParticleStore& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] < 0) m += p.mass[i] * p.velocity[i];
  return m;
}

TEST(ClumpSimulation, OneSphereClumpBouncesAsTheSphere) {
  const double r = 2e-3;
  const Material mat = test_material(0.5, 0.5, 0.1, 1e7);
  SimulationSettings base;
  base.materials = {mat};
  base.walls = {test::floor_plane()};
  base.time_step_s = 2e-6;
  const Vec3 x0{0.001, -0.002, r + 3e-4}, v0{0.3, -0.1, -0.6}, w0{20, -50, 30};
  SimulationSettings as_sphere = base;
  as_sphere.particles = {sphere(x0, r, v0, w0)};
  SimulationSettings as_clump = base;
  as_clump.clump_templates = {make_template({{{0.01, 0.02, 0.03}, r}})};
  as_clump.clumps = {clump_at(x0, Quaternion::about({0.6, 0.8, 0}, 0.7), v0, w0)};
  Simulation a = test::make_simulation(as_sphere);
  Simulation b = test::make_simulation(as_clump);
  ASSERT_EQ(b.bodies().size(), 1u);
  EXPECT_DOUBLE_EQ(b.bodies().mass[0], a.particles().mass[0]);
  double dx = 0, dv = 0, dw = 0;
  std::size_t touching = 0;
  for (int k = 0; k < 4000; ++k) {
    a.step();
    b.step();
    touching += a.wall_contacts();
    dx = std::max(dx, norm(a.particles().position[0] - b.bodies().position[0]));
    dv = std::max(dv, norm(a.particles().velocity[0] - b.bodies().velocity[0]));
    dw = std::max(dw, norm(a.particles().omega[0] - b.bodies().omega(0)));
  }
  ASSERT_GT(touching, 100u);
  EXPECT_GT(a.particles().velocity[0].z, 0.1);  // it bounced
  // Differences are round-off of the rotation splitting (a sphere's omega is constant under it).
  EXPECT_LT(dx, 1e-12 * r);
  EXPECT_LT(dv, 1e-12);
  EXPECT_LT(dw, 1e-12 * norm(w0));
  EXPECT_NEAR(a.energies().total_j() / b.energies().total_j(), 1.0, 1e-12);
}

// Transverse moment of inertia (per unit density, about an axis through the centre of mass
// perpendicular to the line of centres) of the lens shared by two spheres of radius R whose
// centres are d apart, by Simpson's rule over its slices (an independent integration).
double lens_transverse_moment(double R, double d) {
  const double h = R - 0.5 * d;
  const int n = 20000;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double x = h * k / n;
    const double rho2 = R * R - (x + 0.5 * d) * (x + 0.5 * d);
    const double f = kPi * x * x * rho2 + 0.25 * kPi * rho2 * rho2;
    sum += f * (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2));
  }
  return 2.0 * sum * h / n / 3.0;
}

TEST(ClumpSimulation, TwoSphereBodyCarriesTheUnionsMassAndInertia) {
  const double R = 1e-3, d = 1e-3;
  const Material mat = test_material();
  SimulationSettings s;
  s.materials = {mat};
  s.gravity_m_s2 = {};
  s.time_step_s = 1e-6;
  s.clump_templates = {make_template({{{-0.5 * d, 0, 0}, R}, {{0.5 * d, 0, 0}, R}}, 240)};
  // Principal frame: x along the line of centres. Spin about it and across it.
  const Quaternion q = Quaternion::about(Vec3{1, 1, 1} * (1.0 / std::sqrt(3.0)), 0.4);
  const Vec3 w_body{30.0, 0.0, 40.0};
  s.clumps = {clump_at({0, 0, 0}, q, {0.2, 0, 0}, q.rotate(w_body))};
  Simulation sim = test::make_simulation(s);
  const double rho = mat.density_kg_m3;
  const double sphere_v = 4.0 / 3.0 * kPi * R * R * R;
  const double lens_v = kPi * (4 * R + d) * (2 * R - d) * (2 * R - d) / 12.0;
  const double mass = rho * (2 * sphere_v - lens_v);
  const double h = R - 0.5 * d;
  const double cap = kPi * h * h * h * (20 * R * R - 15 * R * h + 3 * h * h) / 30.0;
  const double axial = rho * (2 * 0.4 * sphere_v * R * R - 2 * cap);
  const double transverse =
      rho * (2 * (0.4 * sphere_v * R * R + sphere_v * 0.25 * d * d) - lens_transverse_moment(R, d));
  const EnergyReport e = sim.energies();
  EXPECT_NEAR(e.translational_j / (0.5 * mass * 0.04), 1.0, 1e-3);
  const double rot = 0.5 * (axial * w_body.x * w_body.x + transverse * w_body.z * w_body.z);
  EXPECT_NEAR(e.rotational_j / rot, 1.0, 2e-3);
  // Angular momentum in the world frame: I_axial w_x along the axis, I_t w_z across it.
  const Vec3 l = sim.bodies().angular_momentum(0);
  const Vec3 expected = q.rotate({axial * w_body.x, 0.0, transverse * w_body.z});
  EXPECT_LT(norm(l - expected) / norm(expected), 2e-3);
  // Members are where the body puts them, d apart along the rotated axis.
  const auto& p = sim.particles();
  EXPECT_NEAR(norm(p.position[0] - p.position[1]), d, 1e-12);
  EXPECT_NEAR(std::abs(dot(p.position[1] - p.position[0], q.rotate({1, 0, 0}))), d, 1e-12);
  sim.run_steps(2000);
  EXPECT_EQ(sim.particle_contacts(), 0u);  // members of one body never touch each other
  EXPECT_NEAR(norm(sim.particles().position[0] - sim.particles().position[1]), d, 1e-12);
}

SimulationSettings grain_on_floor(const Quaternion& q, double lift_m, Vec3 v = {}, Vec3 w = {}) {
  SimulationSettings s;
  Material mat = test_material(0.5, 0.5, 0.1, 1e7);
  mat.density_kg_m3 = 1450.0;
  s.materials = {mat};
  s.walls = {test::floor_plane()};
  s.clump_templates = {grain()};
  s.clumps = {clump_at({0.001, 0.002, touching_height(s.clump_templates[0], q) + lift_m}, q, v, w)};
  s.time_step_s = 3e-6;
  return s;
}

TEST(ClumpSimulation, GrainAtRestOnAPlaneDoesNotCreep) {
  Simulation sim = test::make_simulation(grain_on_floor(Quaternion::about({0, 0, 1}, 0.3), 1e-6));
  sim.run_steps(40000);  // settle (0.12 s: many contact periods)
  ASSERT_GE(sim.wall_contacts(), 3u);  // resting on three or more members
  const Vec3 x0 = sim.bodies().position[0];
  const Quaternion q0 = sim.bodies().orientation[0];
  sim.run_steps(100000);
  const double small_radius = sim.clump_templates()[0].members[1].radius_m;
  const Vec3 x1 = sim.bodies().position[0];
  const Quaternion q1 = sim.bodies().orientation[0];
  EXPECT_LT(norm(x1 - x0), 1e-3 * small_radius) << norm(x1 - x0);
  const double turned = 2.0 * std::acos(std::min(1.0, std::abs(q0.w * q1.w + q0.x * q1.x + q0.y * q1.y + q0.z * q1.z)));
  EXPECT_LT(turned, 1e-3);
  EXPECT_LT(norm(sim.bodies().velocity[0]), 1e-6);
}

TEST(ClumpSimulation, TumblingInFlightKeepsAngularMomentumAndEnergy) {
  SimulationSettings s;
  s.materials = {test_material()};
  s.clump_templates = {asymmetric_top()};
  s.clumps = {clump_at({0, 0, 0.1}, Quaternion::about({0, 0.6, 0.8}, 1.0), {0.1, 0.05, 0.8}, {30, 50, 80})};
  s.time_step_s = 1e-5;
  Simulation sim = test::make_simulation(s);
  const Vec3 l0 = sim.bodies().angular_momentum(0);
  const double e0 = sim.energies().total_j();
  const double rot0 = sim.energies().rotational_j;
  double worst_l = 0.0, worst_e = 0.0;
  for (int k = 0; k < 20000; ++k) {  // 0.2 s, about 3 turns
    sim.step();
    worst_l = std::max(worst_l, norm(sim.bodies().angular_momentum(0) - l0) / norm(l0));
    worst_e = std::max(worst_e, std::abs(sim.energies().total_j() - e0) / rot0);
  }
  EXPECT_LT(worst_l, 1e-12) << worst_l;
  EXPECT_LT(worst_e, 1e-5) << worst_e;  // bounded splitting error of the rotation
  // Free fall of the centre of mass is exact under velocity Verlet.
  EXPECT_NEAR(sim.bodies().position[0].z, 0.1 + 0.8 * 0.2 - 0.5 * 9.81 * 0.04, 1e-12);
}

TEST(ClumpSimulation, DroppedGrainLosesEnergyOnlyInContact) {
  Simulation sim = test::make_simulation(grain_on_floor(Quaternion::about({0.6, 0, 0.8}, 0.8), 3e-3, {0.1, 0, 0}, {0, 40, 10}));
  double e_prev = sim.energies().total_j();
  const double e0 = e_prev;
  double worst_flight = 0.0;
  std::size_t contact_steps = 0;
  bool prev_contact = false;
  for (int k = 0; k < 60000; ++k) {
    sim.step();
    const bool contact = sim.wall_contacts() > 0;
    const double e = sim.energies().total_j();
    if (!contact && !prev_contact) worst_flight = std::max(worst_flight, std::abs(e - e_prev) / e0);
    contact_steps += contact;
    prev_contact = contact;
    e_prev = e;
  }
  ASSERT_GT(contact_steps, 100u);
  EXPECT_LT(worst_flight, 1e-9) << worst_flight;
  EXPECT_LT(sim.energies().total_j() - sim.energies().gravitational_j, 0.5 * (e0 - sim.energies().gravitational_j));
}

TEST(ClumpSimulation, TorqueFreeAsymmetricTopPrecessesAtEulersRate) {
  // Spin about the axis of the largest moment with a small wobble: the wobble turns at
  // Omega = w3 sqrt((I3 - I1)(I3 - I2) / (I1 I2)) (linearised Euler equations).
  SimulationSettings s;
  s.materials = {test_material()};
  s.gravity_m_s2 = {};
  s.clump_templates = {asymmetric_top()};
  const Quaternion q = Quaternion::about({0.3, -0.4, 0.866}, 2.0).normalized();
  const double w3 = 200.0;
  s.clumps = {clump_at({0, 0, 0}, q, {}, q.rotate({2.0, 0.0, w3}))};
  s.time_step_s = 2e-5;  // 0.004 rad of spin per step
  Simulation sim = test::make_simulation(s);
  const Vec3 I = sim.bodies().principal_inertia[0];
  ASSERT_LT(I.x, I.y);
  ASSERT_LT(I.y, I.z);
  ASSERT_GT((I.y - I.x) / I.y, 0.1);
  const double omega = w3 * std::sqrt((I.z - I.x) * (I.z - I.y) / (I.x * I.y));
  double prev = sim.bodies().body_momentum[0].x, t_first = -1.0, t_last = -1.0;
  int crossings = 0;
  while (sim.time_s() < 12.0 * 2.0 * kPi / omega) {
    sim.step();
    const double now = sim.bodies().body_momentum[0].x;
    if (prev > 0.0 && now <= 0.0) {  // downward zero crossing, interpolated
      const double t = sim.time_s() - sim.time_step_s() * now / (now - prev);
      if (t_first < 0) t_first = t;
      t_last = t;
      ++crossings;
    }
    prev = now;
  }
  ASSERT_GE(crossings, 10);
  const double period = (t_last - t_first) / (crossings - 1);
  EXPECT_NEAR(period * omega / (2.0 * kPi), 1.0, 2e-3) << period;
}

SimulationSettings free_space(std::vector<ClumpTemplate> templates) {
  SimulationSettings s;
  s.materials = {test_material(0.5, 0.5, 0.0, 1e7)};
  s.gravity_m_s2 = {};
  s.clump_templates = std::move(templates);
  s.time_step_s = 2e-6;
  return s;
}

TEST(ClumpSimulation, ClumpClumpCollisionConservesMomentum) {
  SimulationSettings s = free_space({grain()});
  s.clumps = {clump_at({-0.0025, 0.0008, 0}, Quaternion::about({0, 0, 1}, 0.4), {0.4, 0, 0}, {0, 0, 30}),
              clump_at({0.0025, -0.0004, 0.0003}, Quaternion::about({1, 0, 0}, 1.1), {-0.3, 0.05, 0}, {10, 0, 0})};
  Simulation sim = test::make_simulation(s);
  const Vec3 p0 = linear_momentum(sim), l0 = body_angular_momentum(sim, {});
  std::size_t touching = 0;
  for (int k = 0; k < 8000; ++k) {
    sim.step();
    touching += sim.particle_contacts();
  }
  ASSERT_GT(touching, 100u);
  EXPECT_EQ(sim.particle_contacts(), 0u);  // apart again
  EXPECT_GT(std::abs(sim.bodies().velocity[0].x - 0.4), 0.1);  // the collision changed them
  EXPECT_LT(norm(linear_momentum(sim) - p0) / norm(p0), 1e-12);
  const double l_scale = norm(l0) + sim.bodies().mass[0] * 0.4 * 0.0025;
  EXPECT_LT(norm(body_angular_momentum(sim, {}) - l0) / l_scale, 1e-12);
}

TEST(ClumpSimulation, ClumpSphereCollisionConservesMomentum) {
  SimulationSettings s = free_space({grain()});
  s.clumps = {clump_at({0, 0, 0}, Quaternion::about({0, 1, 0}, 0.5), {}, {0, 20, 0})};
  s.particles = {sphere({0.004, 0.0007, 0.0002}, 1e-3, {-0.5, 0, 0})};
  Simulation sim = test::make_simulation(s);
  const Vec3 p0 = linear_momentum(sim), l0 = body_angular_momentum(sim, {});
  std::size_t touching = 0;
  for (int k = 0; k < 6000; ++k) {
    sim.step();
    touching += sim.particle_contacts();
  }
  ASSERT_GT(touching, 50u);
  EXPECT_GT(norm(sim.bodies().velocity[0]), 0.05);
  EXPECT_LT(norm(linear_momentum(sim) - p0) / norm(p0), 1e-12);
  const double l_scale = norm(l0) + norm(p0) * 0.004;
  EXPECT_LT(norm(body_angular_momentum(sim, {}) - l0) / l_scale, 1e-12);
}

TEST(ClumpSimulation, GrainOnAMeshedPlaneMovesAsOnTheAnalyticPlane) {
  const Quaternion q = Quaternion::about({0.6, 0, 0.8}, 0.8);
  SimulationSettings analytic = grain_on_floor(q, 3e-4, {0.1, 0, -0.3}, {0, 40, 10});
  SimulationSettings meshed = analytic;
  meshed.walls.clear();
  MeshWallSettings floor;
  floor.name = "floor";
  const int n = 10;
  const double L = 0.04;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) floor.vertices_m.push_back({-0.5 * L + L * i / n, -0.5 * L + L * j / n, 0.0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      floor.triangles.push_back({a, b, d});
      floor.triangles.push_back({a, d, c});
    }
  meshed.meshes = {floor};
  Simulation a = test::make_simulation(analytic);
  Simulation m = test::make_simulation(meshed);
  double dx = 0.0;
  std::size_t touches = 0;
  for (int k = 0; k < 6000; ++k) {
    a.step();
    m.step();
    touches += m.mesh_contacts();
    dx = std::max(dx, norm(a.bodies().position[0] - m.bodies().position[0]));
  }
  ASSERT_GT(touches, 100u);
  EXPECT_LT(dx, 1e-12);
  EXPECT_LT(norm(a.wall_loads()[0].force_n - m.mesh_loads()[0].force_n), 1e-9);
}

TEST(ClumpSimulation, BadClumpsAreRefusedWithAClearMessage) {
  SimulationSettings s = free_space({grain()});
  s.clumps = {clump_at({0, 0, 0}, {}, {}, {}, 3)};
  auto r = Simulation::create(s);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("clump 0: clump template index 3 out of range (1 templates)"), std::string::npos) << r.error();
  s.clumps = {clump_at({0, 0, 0}, Quaternion{0, 0, 0, 0})};
  r = Simulation::create(s);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("orientation"), std::string::npos) << r.error();
  s.clump_templates[0].members.clear();
  r = Simulation::create(s);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("has no member spheres"), std::string::npos) << r.error();
}

}  // namespace
}  // namespace plowshare::dem
