#include "design/PlowshareCellRun.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "dem/Hdf5Output.h"
#include "dem/Simulation.h"

namespace plowshare::design {
namespace {

using dem::Vec3;

// Rod-up instants passed before `angle`.
long long tops_before(double angle) { return (long long)std::floor(turns_since_rod_up(angle)); }

std::vector<double> axial_by_id(const dem::ParticleStore& p) {
  std::vector<double> y(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) y[p.id[i]] = p.position[i].y;
  return y;
}

double axial_sum(const std::vector<Vec3>& sums, const std::vector<std::uint32_t>& triangles) {
  double s = 0.0;
  for (auto t : triangles) s += sums[t].y;
  return s;
}

// Marks the particles (by id) that hold a contact with mesh `mesh`.
void mark_engaged(const dem::ParticleStore& p, std::size_t mesh, std::vector<std::uint8_t>& engaged) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int k = 0; k < dem::kMeshSlots; ++k) {
      if (p.mesh_slots[i * dem::kMeshSlots + k].mesh == std::int32_t(mesh)) {
        engaged[p.id[i]] = 1;
        break;
      }
    }
  }
}

}  // namespace

CellRunRecord run_plowshare_cell(const PlowshareCell& cell, const CellRunSettings& rs) {
  auto created = dem::Simulation::create(cell.settings);
  if (!created) throw std::runtime_error("the engine refused the cell: " + created.error());
  dem::Simulation sim = std::move(created).value();
  CellRunRecord rec;
  rec.warnings = sim.warnings();
  rec.particles = sim.particles().size();
  rec.time_step_s = sim.time_step_s();

  std::unique_ptr<dem::Hdf5Output> output;
  if (!rs.h5_path.empty()) {
    auto made = dem::Hdf5Output::create({rs.h5_path.string(), 50});
    if (!made) throw std::runtime_error(made.error());
    output = std::move(made).value();
  }
  const double dt = sim.time_step_s();
  const auto sample_steps = std::max<std::uint64_t>(1, std::llround(rs.output_interval_s / dt));
  const auto snapshot_steps = std::max<std::uint64_t>(1, std::llround(rs.snapshot_interval_s / dt));
  const auto total_steps = std::uint64_t(std::ceil(rs.end_time_s / dt - 1e-9));
  const std::size_t plow = cell.plowshare_mesh;
  const Vec3 axis = cell.shaft_axis;

  if (output) {
    output->on_start(sim);
    output->on_sample(sim);
    output->on_snapshot(sim);
  }

  // Per-step sums over the current output interval.
  double moment_sum = 0.0, axial_force_sum = 0.0, angle_sum = 0.0, time_sum = 0.0;
  std::uint64_t interval_steps = 0;
  double left_before = 0.0, right_before = 0.0;
  std::uint64_t evaluations_before = sim.triangle_force_evaluations();

  // Pass bookkeeping (after the ramp, rod-up to rod-up).
  bool window_open = false;
  long long last_tops = tops_before(sim.mesh_angle_rad(plow));
  std::vector<double> pass_start;
  std::vector<std::uint8_t> engaged;
  std::vector<AxialSnapshot> axial_snapshots;
  std::vector<Vec3> window_start_sums;
  std::uint64_t window_start_evaluations = 0;
  bool window_closed = false;
  std::vector<Vec3> window_end_sums;
  std::uint64_t window_end_evaluations = 0;

  const auto started = std::chrono::steady_clock::now();
  auto last_report = started;
  for (std::uint64_t step = 1; step <= total_steps; ++step) {
    sim.step();
    const dem::WallLoad& load = sim.mesh_loads()[plow];
    moment_sum += -dot(load.torque_nm, axis);
    axial_force_sum += load.force_n.y;
    angle_sum += sim.mesh_angle_rad(plow);
    time_sum += sim.time_s();
    ++interval_steps;

    if (step % sample_steps == 0 || step == total_steps) {
      const auto& sums = sim.triangle_force_sum(plow);
      const double left_now = axial_sum(sums, cell.wings.left);
      const double right_now = axial_sum(sums, cell.wings.right);
      const auto evals = sim.triangle_force_evaluations();
      const double per_eval = evals > evaluations_before ? 1.0 / double(evals - evaluations_before) : 0.0;
      LoadSample s;
      s.time_s = time_sum / double(interval_steps);
      s.rod_angle_rad = angle_sum / double(interval_steps);
      s.moment_nm = moment_sum / double(interval_steps);
      s.net_axial_force_n = axial_force_sum / double(interval_steps);
      s.left_wing_axial_force_n = (left_now - left_before) * per_eval;
      s.right_wing_axial_force_n = (right_now - right_before) * per_eval;
      if (!std::isfinite(s.moment_nm) || !std::isfinite(s.net_axial_force_n) ||
          !std::isfinite(s.left_wing_axial_force_n) || !std::isfinite(s.right_wing_axial_force_n)) {
        throw std::runtime_error("the simulation diverged (non-finite plowshare load) at t = " +
                                 std::to_string(sim.time_s()) + " s");
      }
      rec.history.push_back(s);
      left_before = left_now;
      right_before = right_now;
      evaluations_before = evals;
      moment_sum = axial_force_sum = angle_sum = time_sum = 0.0;
      interval_steps = 0;

      const long long tops = tops_before(sim.mesh_angle_rad(plow));
      if (window_open) mark_engaged(sim.particles(), plow, engaged);
      if (tops > last_tops && sim.time_s() >= cell.ramp_end_time_s) {
        std::vector<double> now = axial_by_id(sim.particles());
        if (window_open) {
          if (!window_closed) rec.passes.push_back(pass_axial_displacement(pass_start, now, engaged));
          // The force map and the snapshots cover the revolutions the metrics average.
          if (!window_closed && rs.revolutions > 0 && rec.passes.size() >= std::size_t(rs.revolutions)) {
            window_closed = true;
            window_end_sums = sums;
            window_end_evaluations = evals;
          }
        } else {
          window_open = true;
          window_start_sums = sums;
          window_start_evaluations = evals;
        }
        pass_start = std::move(now);
        engaged.assign(pass_start.size(), 0);
      }
      last_tops = tops;
      if (output) output->on_sample(sim);
    }
    if (step % snapshot_steps == 0) {
      if (output) output->on_snapshot(sim);
      if (window_open && !window_closed) axial_snapshots.push_back({sim.time_s(), axial_by_id(sim.particles())});
    }
    const auto now = std::chrono::steady_clock::now();
    if (rs.progress && (std::chrono::duration<double>(now - last_report).count() >= rs.progress_every_wall_s ||
                        step == total_steps)) {
      last_report = now;
      const double wall = std::chrono::duration<double>(now - started).count();
      CellProgress p;
      p.simulated_time_s = sim.time_s();
      p.end_time_s = rs.end_time_s;
      p.particles = sim.particles().size();
      p.particle_steps_per_s = wall > 0.0 ? double(step) * double(p.particles) / wall : 0.0;
      p.seconds_left = wall / double(step) * double(total_steps - step);
      rs.progress(p);
    }
  }
  if (output) {
    output->on_finish(sim);
    if (!output->error().empty()) throw std::runtime_error(output->error());
  }
  rec.steps = total_steps;
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  rec.particle_steps_per_s = rec.wall_s > 0.0 ? double(total_steps) * double(rec.particles) / rec.wall_s : 0.0;

  // Force map over the evaluated window.
  const auto& sums = window_closed ? window_end_sums : sim.triangle_force_sum(plow);
  const auto evals = window_closed ? window_end_evaluations : sim.triangle_force_evaluations();
  rec.mean_triangle_force_n.assign(sums.size(), Vec3{});
  if (window_open && evals > window_start_evaluations) {
    const double inv = 1.0 / double(evals - window_start_evaluations);
    for (std::size_t t = 0; t < sums.size(); ++t) rec.mean_triangle_force_n[t] = (sums[t] - window_start_sums[t]) * inv;
  }
  const auto& mesh = cell.settings.meshes[plow];
  std::vector<std::string> names = mesh.patch_names;
  if (mesh.face_patch.empty()) names = {"unlabelled"};
  rec.patch_forces.resize(names.size());
  for (std::size_t k = 0; k < names.size(); ++k) rec.patch_forces[k].patch = names[k];
  for (std::size_t t = 0; t < sums.size(); ++t) {
    const std::size_t k = mesh.face_patch.empty() ? 0 : mesh.face_patch[t];
    rec.patch_forces[k].mean_force_n += rec.mean_triangle_force_n[t];
  }

  const double max_lag = cell.revolution_period_s;
  try {
    if (axial_snapshots.size() >= 4) {
      rec.dispersion = axial_dispersion(axial_snapshots, max_lag);
    } else {
      rec.dispersion_note = "fewer than four axial snapshots after the ramp";
    }
  } catch (const std::invalid_argument& e) {
    rec.dispersion_note = e.what();
  }
  return rec;
}

}  // namespace plowshare::design
