// Mesh walls in the contact loop: a plane meshed coarsely or finely must act exactly as the
// analytic plane, the history must survive crossing triangles, and the force map must add up
// to the mesh's load.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "DemTestSupport.h"
#include "dem/Checkpoint.h"

namespace plowshare::dem {
namespace {

using test::sphere;
using test::test_material;

constexpr double kR = 2e-3;

// The square [-L/2, L/2]^2 at z = 0, n x n cells, normals +z.
MeshWallSettings meshed_floor(double L, int n) {
  MeshWallSettings m;
  m.name = "meshed floor";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices_m.push_back({-0.5 * L + L * i / n, -0.5 * L + L * j / n, 0.0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  return m;
}

SimulationSettings base(const Material& mat, Vec3 x, Vec3 v) {
  SimulationSettings s;
  s.materials = {mat};
  s.particles = {sphere(x, kR, v)};
  s.time_step_s = 2e-6;
  return s;
}

TEST(MeshWallSimulation, MeshedPlaneBouncesExactlyLikeTheAnalyticPlane) {
  const Material mat = test_material(0.5, 0.5, 0.0, 1e7);
  // Landing inside a cell, on an edge and on a vertex of the fine mesh.
  for (const Vec3 x0 : {Vec3{0.0031, -0.0017, kR + 2e-4}, Vec3{0.004, 0.0013, kR + 2e-4}, Vec3{0.004, 0.004, kR + 2e-4}}) {
    SimulationSettings analytic = base(mat, x0, {0.05, 0.0, -0.5});
    analytic.walls = {test::floor_plane()};
    Simulation a = test::make_simulation(analytic);
    for (int cells : {1, 25}) {
      SimulationSettings meshed = base(mat, x0, {0.05, 0.0, -0.5});
      meshed.meshes = {meshed_floor(0.1, cells)};
      Simulation m = test::make_simulation(meshed);
      Simulation ref = test::make_simulation(analytic);
      double worst_x = 0.0, worst_v = 0.0, worst_f = 0.0;
      for (int k = 0; k < 2000; ++k) {
        ref.step();
        m.step();
        worst_x = std::max(worst_x, norm(ref.particles().position[0] - m.particles().position[0]));
        worst_v = std::max(worst_v, norm(ref.particles().velocity[0] - m.particles().velocity[0]));
        worst_f = std::max(worst_f, norm(ref.wall_loads()[0].force_n - m.mesh_loads()[0].force_n));
      }
      EXPECT_LT(worst_x, 1e-12) << cells << " cells";
      EXPECT_LT(worst_v, 1e-9) << cells << " cells";
      EXPECT_LT(worst_f, 1e-9) << cells << " cells";
      EXPECT_GT(ref.particles().velocity[0].z, 0.1);  // it did bounce
      EXPECT_EQ(m.mesh_slot_overflows(), 0u);
    }
  }
}

TEST(MeshWallSimulation, SlidingToRollingAcrossTrianglesMatchesTheAnalyticPlane) {
  // mu 0.3, v0 0.5 m/s: the sphere slides about 12 mm across 5 mm cells before it rolls, so
  // the tangential history must be carried from triangle to triangle.
  const double mu = 0.3, v0 = 0.5;
  const Material mat = test_material(0.5, mu, 0.0, 1e8);
  auto transition = [&](bool meshed) {
    SimulationSettings s = base(mat, {-0.02, 0.0013, kR - 1e-7}, {});
    if (meshed) {
      s.meshes = {meshed_floor(0.1, 20)};
    } else {
      s.walls = {test::floor_plane()};
    }
    Simulation sim = test::make_simulation(s);
    sim.run_steps(3000);  // settle onto the static overlap
    sim.mutable_particles().velocity[0] = {v0, 0, 0};
    const double t0 = sim.time_s();
    double prev_slip = v0, prev_t = t0;
    for (int k = 0; k < 100000; ++k) {
      sim.step();
      const auto& p = sim.particles();
      const double lever = kR - 0.5 * (kR - p.position[0].z);
      const double slip = p.velocity[0].x - p.omega[0].y * lever;
      if (slip <= 0.0) {
        const double f = prev_slip / (prev_slip - slip);
        return std::pair{prev_t + f * (sim.time_s() - prev_t) - t0, p.velocity[0].x};
      }
      prev_slip = slip;
      prev_t = sim.time_s();
    }
    return std::pair{-1.0, 0.0};
  };
  const auto [t_plane, v_plane] = transition(false);
  const auto [t_mesh, v_mesh] = transition(true);
  ASSERT_GT(t_plane, 0.0);
  ASSERT_GT(t_mesh, 0.0);
  // The issue asks for 0.5 %; the mesh reproduces the plane to round-off.
  EXPECT_NEAR(t_mesh / t_plane, 1.0, 1e-9);
  EXPECT_NEAR(v_mesh / v_plane, 1.0, 1e-9);
  EXPECT_NEAR(v_mesh / v0, 5.0 / 7.0, 0.01);
}

TEST(MeshWallSimulation, LoadSplitsIntoNormalAndTangentialParts) {
  // A sphere sliding on a meshed floor: the normal part of the floor's load is its weight, the
  // tangential part the Coulomb drag mu m g along the motion, and the normal part's torque is
  // that of the weight at the contact point.
  const double mu = 0.3;
  const Material mat = test_material(0.5, mu, 0.0, 1e7);
  const double weight = test::sphere_mass(mat, kR) * 9.81;
  const double delta = test::resting_overlap(test::effective_youngs(mat), kR, weight);
  SimulationSettings s = base(mat, {0.001, 0.002, kR - delta}, {0.3, 0.0, 0.0});
  s.meshes = {meshed_floor(0.1, 25)};
  Simulation sim = test::make_simulation(s);
  sim.run_steps(200);  // sliding until 2 v0 / (7 mu g) = 0.029 s; this is 4e-4 s
  const WallLoad& load = sim.mesh_loads()[0];
  const NormalLoad& normal = sim.mesh_normal_loads()[0];
  EXPECT_NEAR(normal.force_n.z / -weight, 1.0, 0.01);
  const Vec3 tangential = load.force_n - normal.force_n;
  EXPECT_NEAR(tangential.x / (mu * weight), 1.0, 0.01);
  EXPECT_NEAR(tangential.z / weight, 0.0, 1e-9);
  const Vec3 contact = sim.particles().position[0] - Vec3{0.0, 0.0, kR - 0.5 * delta};
  EXPECT_LT(norm(normal.torque_nm - cross(contact, normal.force_n)), 1e-3 * norm(normal.torque_nm));
  EXPECT_GT(norm(load.force_torque_nm - normal.torque_nm), 0.1 * norm(normal.torque_nm));
}

TEST(MeshWallSimulation, ForceMapAddsUpToTheMeshLoad) {
  const Material mat = test_material(0.5, 0.5, 0.0, 1e7);
  SimulationSettings s;
  s.materials = {mat};
  s.time_step_s = 2e-6;
  for (int k = 0; k < 20; ++k) s.particles.push_back(sphere({-0.02 + 0.002 * k, 0.001 * (k % 3), kR + 1e-4}, kR, {0, 0, -0.3}));
  s.meshes = {meshed_floor(0.1, 20)};
  Simulation sim = test::make_simulation(s);
  Vec3 load_sum{};
  for (int k = 0; k < 500; ++k) {
    sim.step();
    load_sum += sim.mesh_loads()[0].force_n;
    // Without rolling resistance the torque from the forces alone is the whole torque.
    ASSERT_LE(norm(sim.mesh_loads()[0].torque_nm - sim.mesh_loads()[0].force_torque_nm),
              1e-12 * (1.0 + norm(sim.mesh_loads()[0].torque_nm)));
  }
  Vec3 map_sum{};
  for (const auto& f : sim.triangle_force_sum(0)) map_sum += f;
  ASSERT_GT(std::abs(load_sum.z), 0.0);
  // One force evaluation per step, plus the first one before the first step (no contact yet).
  EXPECT_EQ(sim.triangle_force_evaluations(), 501u);
  EXPECT_NEAR(norm(map_sum - load_sum) / norm(load_sum), 0.0, 1e-12);
  sim.reset_triangle_forces();
  EXPECT_EQ(sim.triangle_force_evaluations(), 0u);
}

}  // namespace
}  // namespace plowshare::dem

namespace plowshare::dem {
namespace {

MeshWallSettings paddle(Vec3 centre, Vec3 half) {
  MeshWallSettings m;
  m.name = "paddle";
  for (int k = 0; k < 8; ++k) {
    m.vertices_m.push_back({centre.x + (k & 1 ? half.x : -half.x), centre.y + (k >> 1 & 1 ? half.y : -half.y),
                            centre.z + (k >> 2 & 1 ? half.z : -half.z)});
  }
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// A closed box of spheres in a loose lattice around a flat paddle that spins up to 40 rad/s
// about y.
SimulationSettings paddle_in_a_box(const Material& mat) {
  SimulationSettings s;
  s.materials = {mat};
  s.time_step_s = 1e-6;
  s.walls = {test::box_wall({-0.03, -0.015, -0.03}, {0.03, 0.015, 0.03}, false)};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 6; ++k) {
        const Vec3 x{-0.0235 + 0.0094 * i, -0.009 + 0.009 * j, -0.0235 + 0.0094 * k};
        if (std::abs(x.z) < 0.006 && std::abs(x.x) < 0.02) continue;  // clear of the paddle
        s.particles.push_back(sphere(x, kR));
      }
  MeshWallSettings blade = paddle({0, 0, 0}, {0.02, 0.012, 0.002});
  RotationProfile spin;
  spin.axis = {0, 1, 0};
  spin.ramp_time_s = 0.002;
  spin.final_omega_rad_s = 40.0;
  blade.rotation = spin;
  s.meshes = {blade};
  return s;
}

// A thin blade at the chopper's 1500 rpm sweeps past a resting sphere, one at a time (a hit sphere
// outruns the blade and would knock the next one away), on three radii and at angles 0.3 .. 2.7
// rad; returns how many it never touched. The search looks particles up in the blade's frame
// every step, so a sphere is missed only if the blade moves more than its half thickness plus
// a radius in one step; the mesh screen is redone before the blade has moved a skin (without
// those screens the blade missed 27 of the 27 spheres).
int spheres_the_blade_missed(double dt_s) {
  const double r = 1e-3, omega = 157.08;  // 1500 rpm: the outer radius passes at 7.9 m/s
  int missed = 0;
  for (double rho : {0.02, 0.035, 0.05})
    for (double theta = 0.3; theta < 2.8; theta += 0.3) {
      SimulationSettings s;
      s.materials = {test_material(0.5, 0.3, 0.0, 1e9)};
      s.gravity_m_s2 = {};
      s.time_step_s = dt_s;
      s.particles = {sphere({rho * std::cos(theta), rho * std::sin(theta), 0.0}, r)};
      MeshWallSettings blade = paddle({0.035, 0, 0}, {0.025, 0.001, 0.005});  // 2 mm thick
      RotationProfile spin;
      spin.axis = {0, 0, 1};
      spin.ramp_time_s = 0.0;
      spin.final_omega_rad_s = omega;
      blade.rotation = spin;
      s.meshes = {blade};
      Simulation sim = test::make_simulation(s);
      bool touched = false;
      const auto steps = std::uint64_t(std::llround((theta + 0.2) / omega / dt_s));
      for (std::uint64_t k = 0; k < steps && !touched; ++k) {
        sim.step();
        for (int m = 0; m < kMeshSlots; ++m) touched |= sim.particles().mesh_slots[m].mesh >= 0;
      }
      missed += touched ? 0 : 1;
    }
  return missed;
}

TEST(MeshWallSimulation, FastBladeDoesNotTunnelThroughRestingSpheres) {
  // At dt 2e-6 s the blade's tip moves 0.016 mm per step against a 2 mm reach (half thickness
  // plus radius) each side: every sphere is hit. At 1e-3 s it moves 3.1 to 7.9 mm and the same
  // check finds spheres missed, so it can tell.
  EXPECT_EQ(spheres_the_blade_missed(2e-6), 0);
  const int coarse = spheres_the_blade_missed(1e-3);
  EXPECT_GT(coarse, 0);
  RecordProperty("missed_at_1e-3_s", coarse);
}

TEST(MeshWallSimulation, RotatingPaddleWorkEqualsTheBedsEnergyGain) {
  // Frictionless, undamped: the paddle's work -integral(omega . torque) dt is all the energy the
  // bed gains (kinetic, gravitational and elastic), up to the integrator's error.
  SimulationSettings s = paddle_in_a_box(test_material(1.0, 0.0, 0.0, 1e7));
  s.models.damping = DampingModel::none;
  s.models.rolling = RollingModel::none;
  Simulation sim = test::make_simulation(s);
  const double e0 = sim.energies().total_j();
  double work = 0.0;
  auto power = [&] {
    const auto& rot = *sim.settings().meshes[0].rotation;
    const Vec3 w = rot.axis * rot.omega_rad_s(sim.time_s());
    return -dot(w, sim.mesh_loads()[0].torque_nm);
  };
  double p_prev = power();
  std::size_t touches = 0;
  for (int k = 0; k < 30000; ++k) {
    sim.step();
    const double p_now = power();
    work += 0.5 * (p_prev + p_now) * sim.time_step_s();
    p_prev = p_now;
    touches += sim.mesh_loads()[0].contacts;
  }
  const double gain = sim.energies().total_j() - e0;
  ASSERT_GT(touches, 1000u);  // the paddle did hit the bed
  ASSERT_GT(work, 1e-5);
  EXPECT_NEAR(gain / work, 1.0, 0.02) << work;
}

// The drive's work from the reported torque, -integral(omega . torque) dt by the trapezoid rule.
struct DriveWork {
  double work_j = 0.0;
  double previous_w;
  explicit DriveWork(const Simulation& sim) : previous_w(power(sim)) {}
  static double power(const Simulation& sim) {
    const auto& rot = *sim.settings().meshes[0].rotation;
    return -dot(rot.axis * rot.omega_rad_s(sim.time_s()), sim.mesh_loads()[0].torque_nm);
  }
  void after_step(const Simulation& sim) {
    const double now = power(sim);
    work_j += 0.5 * (previous_w + now) * sim.time_step_s();
    previous_w = now;
  }
};

TEST(MeshWallSimulationThreaded, PaddleWorkIsTheBedsEnergyGainPlusWhatItsContactsDissipated) {
  // The power balance with every loss on (dashpots, friction, cdt rolling), on two threads: the
  // paddle's work from its reported torque equals the energy ledger's wall work, and that equals
  // the change of the bed's energy plus what the contacts took. Most of the work is dissipated.
  SimulationSettings s = paddle_in_a_box(test_material(0.5, 0.5, 0.2, 1e7));
  s.models.rolling = RollingModel::cdt;
  s.energy_ledger = true;
  s.threads = 2;
  s.min_particles_per_thread = 1;
  Simulation sim = test::make_simulation(s);
  const double e0 = sim.energies().total_j();
  DriveWork drive(sim);
  for (int k = 0; k < 30000; ++k) {
    sim.step();
    drive.after_step(sim);
  }
  const EnergyLedger& l = sim.energy_ledger();
  const double gain = sim.energies().total_j() - e0;
  ASSERT_GT(drive.work_j, 1e-4);
  EXPECT_NEAR(l.wall_work_j / drive.work_j, 1.0, 0.005);
  EXPECT_NEAR((gain + l.absorbed_j()) / l.wall_work_j, 1.0, 0.01)  // measured 1.0012
      << "gain " << gain << " damping " << l.normal_damping_j << " tangential " << l.tangential_j
      << " rolling " << l.rolling_j;
  EXPECT_GT(l.absorbed_j(), 0.3 * l.wall_work_j);
  EXPECT_GT(l.normal_damping_j, 0.0);
  EXPECT_GT(l.tangential_j, 0.0);
  EXPECT_GT(l.rolling_j, 0.0);
}

// Bit k of a sphere's mesh slot mask is set exactly while slot k holds a contact: the step
// reads the mask, not the slots, to find a sphere free of mesh contacts, and a checkpoint holds
// the slots only, so a restart must derive the same mask or a contact in flight would lose its
// history to a new one taken into the same slot.
std::uint8_t mask_from_slots(const ParticleStore& p, std::size_t i) {
  std::uint8_t m = 0;
  for (int k = 0; k < kMeshSlots; ++k)
    if (p.mesh_slots[i * kMeshSlots + k].mesh >= 0) m |= std::uint8_t(1u << k);
  return m;
}

TEST(MeshWallSimulationThreaded, MeshSlotMaskFollowsTheSlotsAndARestartContinuesBitwise) {
  const auto path = std::filesystem::temp_directory_path() / "dem_mesh_slot_mask_test.bin";
  auto settings = [] {
    SimulationSettings s = paddle_in_a_box(test_material(0.5, 0.5, 0.2, 1e7));
    s.models.rolling = RollingModel::cdt;
    s.threads = 2;  // the threads' ranges weigh the spheres near the mesh, at a restart too
    s.min_particles_per_thread = 1;
    // Off its centre, so that the paddle's bounding sphere moves and the ranges depend on where
    // the paddle is at the rebuild that follows reading the checkpoint.
    s.meshes[0].rotation->origin_m = {0.003, 0, 0};
    return s;
  };
  Simulation original = test::make_simulation(settings());
  std::size_t starts = 0, ends = 0, mismatches = 0;
  std::vector<std::uint8_t> before(original.particles().size(), 0);
  auto in_flight = [&] {
    std::size_t n = 0;
    for (std::uint8_t m : original.particles().mesh_slot_mask) n += m != 0 ? 1 : 0;
    return n;
  };
  // 30000 steps as the energy tests above (the paddle hits the bed), then on to a step with
  // mesh contacts in flight for the checkpoint.
  for (int k = 0; k < 60000 && (k < 30000 || in_flight() == 0); ++k) {
    original.step();
    const ParticleStore& p = original.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::uint8_t m = p.mesh_slot_mask[i];
      mismatches += m != mask_from_slots(p, i) ? 1 : 0;
      const std::uint8_t was = before[p.id[i]];
      starts += std::popcount(unsigned(m & ~was));
      ends += std::popcount(unsigned(was & ~m));
      before[p.id[i]] = m;
    }
  }
  EXPECT_EQ(mismatches, 0u);
  ASSERT_GT(starts, 3u);  // contacts did start and end, so both transitions were checked
  ASSERT_GT(ends, 3u);
  ASSERT_GT(in_flight(), 0u);  // the checkpoint below holds mesh contacts
  ASSERT_FALSE(write_checkpoint(original, path.string()).has_value());
  Simulation restarted = test::make_simulation(settings());
  ASSERT_FALSE(read_checkpoint(path.string(), restarted).has_value());
  for (std::size_t i = 0; i < restarted.particles().size(); ++i)
    EXPECT_EQ(restarted.particles().mesh_slot_mask[i], mask_from_slots(restarted.particles(), i));
  EXPECT_EQ(restarted.thread_range_begin(), original.thread_range_begin());  // written after a rebuild
  original.run_steps(3000);
  restarted.run_steps(3000);
  const auto a = test::by_id(original.particles(), original.particles().omega);
  const auto b = test::by_id(restarted.particles(), restarted.particles().omega);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
  std::filesystem::remove(path);
}

// The mesh screen takes out of the search the spheres farther than two skins from the mesh; it
// must keep every contact the full search finds: the same bits with it and without, on two
// threads, for a paddle that turns about an axis off its centre (so that its bounding ball
// moves) and for one that slides, then turns. The paddle moves faster than the spheres, so
// most screens are those its own shift asks for between neighbour rebuilds.
TEST(MeshWallSimulationThreaded, MeshScreenKeepsEveryContactTheFullSearchFinds) {
  auto settings = [](bool screen, bool slide_then_turn) {
    SimulationSettings s = paddle_in_a_box(test_material(0.5, 0.5, 0.2, 1e7));
    s.models.rolling = RollingModel::cdt;
    s.threads = 2;
    s.min_particles_per_thread = 1;
    s.screen_mesh_spheres = screen;
    if (slide_then_turn) {
      MotionPhase slide;
      slide.kind = MotionPhase::Kind::translation;
      slide.direction = {1, 0, 0};
      slide.final_speed = 0.5;
      slide.end_time_s = 0.01;  // 5 mm along x, into the lattice
      MotionPhase turn;
      turn.kind = MotionPhase::Kind::rotation;
      turn.axis_point_m = {0.005, 0, 0};
      turn.direction = {0, 1, 0};
      turn.start_time_s = 0.01;
      turn.ramp_time_s = 0.002;
      turn.final_speed = 40.0;
      s.meshes[0].rotation.reset();
      s.meshes[0].motion = {slide, turn};
    } else {
      s.meshes[0].rotation->origin_m = {0.003, 0, 0};
    }
    return s;
  };
  for (const bool slide_then_turn : {false, true}) {
    SCOPED_TRACE(slide_then_turn ? "slides, then turns" : "turns off its centre");
    Simulation screened = test::make_simulation(settings(true, slide_then_turn));
    Simulation searched = test::make_simulation(settings(false, slide_then_turn));
    std::size_t touches = 0, load_mismatches = 0;
    for (int k = 0; k < 25000; ++k) {
      screened.step();
      searched.step();
      touches += screened.mesh_loads()[0].contacts;
      load_mismatches += screened.mesh_loads()[0].torque_nm == searched.mesh_loads()[0].torque_nm &&
                                 screened.mesh_loads()[0].force_n == searched.mesh_loads()[0].force_n
                             ? 0
                             : 1;
    }
    ASSERT_GT(touches, 1000u);  // the paddle did hit the bed
    EXPECT_EQ(load_mismatches, 0u);
    using Field = std::vector<Vec3> ParticleStore::*;
    for (const Field field : {Field(&ParticleStore::position), Field(&ParticleStore::velocity), Field(&ParticleStore::omega)}) {
      const auto a = test::by_id(screened.particles(), screened.particles().*field);
      const auto b = test::by_id(searched.particles(), searched.particles().*field);
      EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
    }
    // Screens asked for by the paddle's shift, and spheres of the paddle's bounding ball (those
    // the search would take without the screen) left out of it.
    EXPECT_GT(screened.mesh_screens(), screened.neighbour_rebuilds() + 5);
    const ParticleStore& p = screened.particles();
    std::size_t in_ball = 0;
    for (std::size_t i = 0; i < p.size(); ++i) in_ball += screened.may_touch_mesh(0, p.position[i], p.radius[i]) ? 1 : 0;
    EXPECT_GT(screened.spheres_near_meshes(), 0u);
    EXPECT_LT(2 * screened.spheres_near_meshes(), in_ball);
    RecordProperty(slide_then_turn ? "in_ball_slide_then_turn" : "in_ball_turn", int(in_ball));
    RecordProperty(slide_then_turn ? "near_slide_then_turn" : "near_turn", int(screened.spheres_near_meshes()));
    RecordProperty(slide_then_turn ? "screens_slide_then_turn" : "screens_turn", int(screened.mesh_screens()));
    RecordProperty(slide_then_turn ? "rebuilds_slide_then_turn" : "rebuilds_turn", int(screened.neighbour_rebuilds()));
  }
}

TEST(MeshWallSimulation, TwoMeshContactsStartingInOneStepTakeTwoSlots) {
  // A sphere moving diagonally into the concave corner of a floor and a wall of one mesh meets
  // both faces in the same step (the two distances are computed alike): the second new contact
  // must find the first one's slot taken, not share its history.
  MeshWallSettings corner;
  corner.name = "corner";
  const double L = 0.02;
  corner.vertices_m = {{0, -L, 0}, {L, -L, 0}, {L, L, 0}, {0, L, 0}, {0, -L, L}, {0, L, L}};
  corner.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}};
  const double gap = 2e-5;
  SimulationSettings s =
      base(test_material(0.5, 0.3, 0.0, 1e7), {kR + gap, 0, kR + gap}, {-0.1, 0, -0.1});
  s.gravity_m_s2 = {};
  s.meshes = {corner};
  Simulation sim = test::make_simulation(s);
  for (int k = 0; k < 1000 && sim.mesh_loads()[0].contacts == 0; ++k) sim.step();
  ASSERT_EQ(sim.mesh_loads()[0].contacts, 2u);
  const ParticleStore& p = sim.particles();
  EXPECT_EQ(std::popcount(unsigned(p.mesh_slot_mask[0])), 2);
  EXPECT_EQ(p.mesh_slot_mask[0], mask_from_slots(p, 0));
}

TEST(MeshWallSimulationThreaded, PaddleTorqueIsTheSumOfRCrossFOverItsTriangles) {
  // With friction, damping and rolling resistance, on two threads (each keeps its own triangle
  // contributions, reduced after the loop): the per-triangle r x F, summed over the triangles,
  // is the mesh's torque from its contact forces, step by step; the reported torque differs
  // from it by the rolling couples only.
  SimulationSettings s = paddle_in_a_box(test_material(0.5, 0.5, 0.2, 1e7));
  s.threads = 2;
  s.min_particles_per_thread = 1;  // a small bed would otherwise run on one thread
  Simulation sim = test::make_simulation(s);
  sim.reset_triangle_forces();
  Vec3 from_forces{}, reported{};
  std::size_t touches = 0;
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    from_forces += sim.mesh_loads()[0].force_torque_nm;
    reported += sim.mesh_loads()[0].torque_nm;
    touches += sim.mesh_loads()[0].contacts;
  }
  Vec3 triangles{};
  for (const Vec3& t : sim.triangle_torque_sum(0)) triangles += t;
  ASSERT_GT(touches, 1000u);
  ASSERT_GT(std::abs(from_forces.y), 0.0);
  EXPECT_NEAR(norm(triangles - from_forces) / norm(from_forces), 0.0, 1e-12);
  // The rolling couples are part of the reported torque, and not negligible here.
  EXPECT_GT(std::abs(reported.y - from_forces.y), 1e-3 * std::abs(from_forces.y));
}

}  // namespace
}  // namespace plowshare::dem
