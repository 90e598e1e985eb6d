#include "design/PlowshareCellRun.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "dem/Hdf5Output.h"
#include "dem/Observer.h"
#include "dem/RunController.h"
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
    if (p.mesh_slot_mask[i] == 0) continue;
    for (int k = 0; k < dem::kMeshSlots; ++k) {
      if (p.mesh_slots[i * dem::kMeshSlots + k].mesh == std::int32_t(mesh)) {
        engaged[p.id[i]] = 1;
        break;
      }
    }
  }
}

// What the cell run measures, as an observer of the engine's run loop: every step adds the
// blade's loads to the interval sums, every output interval closes a LoadSample and checks
// for a rod-up instant (passes, the evaluation window), every snapshot keeps the axial
// positions for the dispersion fit.
class CellMeasurement : public dem::Observer {
 public:
  CellMeasurement(const PlowshareCell& cell, const CellRunSettings& rs, std::uint64_t sample_steps,
                  std::uint64_t total_steps, CellRunRecord& rec)
      : cell_(cell), rs_(rs), sample_steps_(sample_steps), total_steps_(total_steps), rec_(rec) {}

  void on_start(const dem::Simulation& sim) override {
    evaluations_before_ = sim.triangle_force_evaluations();
    last_tops_ = tops_before(sim.mesh_angle_rad(cell_.plowshare_mesh));
    started_ = last_report_ = std::chrono::steady_clock::now();
  }

  // Everything measured so far, behind the run's tag (the study's input hash), so that a
  // checkpoint of other inputs is never continued.
  void on_checkpoint(const dem::Simulation&, dem::StateWriter& out) override {
    out.put(std::string("cell-measurement-1"));
    out.put(rs_.run_tag);
    out.put(total_wall_s());
    out.put(rec_.continued_at_s);
    out.put(rec_.history);
    out.put(rec_.passes);
    for (double v : {moment_sum_, axial_force_sum_, angle_sum_, time_sum_, left_before_, right_before_}) out.put(v);
    out.put(interval_steps_);
    out.put(evaluations_before_);
    out.put(std::uint8_t(window_open_));
    out.put(std::uint8_t(window_closed_));
    out.put(last_tops_);
    out.put(pass_start_);
    out.put(engaged_);
    out.put(std::uint64_t(axial_snapshots_.size()));
    for (const auto& a : axial_snapshots_) {
      out.put(a.time_s);
      out.put(a.axial_m);
    }
    out.put(window_start_sums_);
    out.put(window_end_sums_);
    out.put(window_start_evaluations_);
    out.put(window_end_evaluations_);
  }

  dem::ErrorText on_restart(const dem::Simulation& sim, dem::StateReader& in) override {
    std::string layout, tag;
    if (!in.get(layout) || layout != "cell-measurement-1") return "the checkpoint holds no cell measurement";
    if (!in.get(tag) || tag != rs_.run_tag)
      return "the checkpoint belongs to other inputs (run tag " + tag + ", this run " + rs_.run_tag + ")";
    std::uint8_t open = 0, closed = 0;
    std::uint64_t snapshots = 0;
    in.get(wall_before_);
    in.get(rec_.continued_at_s);
    in.get(rec_.history);
    in.get(rec_.passes);
    for (double* v : {&moment_sum_, &axial_force_sum_, &angle_sum_, &time_sum_, &left_before_, &right_before_}) in.get(*v);
    in.get(interval_steps_);
    in.get(evaluations_before_);
    in.get(open);
    in.get(closed);
    in.get(last_tops_);
    in.get(pass_start_);
    in.get(engaged_);
    in.get(snapshots);
    for (std::uint64_t k = 0; k < snapshots && in.ok(); ++k) {
      AxialSnapshot a;
      in.get(a.time_s);
      in.get(a.axial_m);
      axial_snapshots_.push_back(std::move(a));
    }
    in.get(window_start_sums_);
    in.get(window_end_sums_);
    in.get(window_start_evaluations_);
    in.get(window_end_evaluations_);
    if (!in.at_end()) return "the checkpoint's cell measurement is damaged";
    window_open_ = open != 0;
    window_closed_ = closed != 0;
    rec_.continued_at_s.push_back(sim.time_s());
    steps_at_start_ = sim.step_count();
    started_ = last_report_ = std::chrono::steady_clock::now();
    return std::nullopt;
  }

  void on_step(const dem::Simulation& sim) override {
    const std::size_t plow = cell_.plowshare_mesh;
    const dem::WallLoad& load = sim.mesh_loads()[plow];
    moment_sum_ += -dot(load.torque_nm, cell_.shaft_axis);
    axial_force_sum_ += load.force_n.y;
    angle_sum_ += sim.mesh_angle_rad(plow);
    time_sum_ += sim.time_s();
    ++interval_steps_;
    const std::uint64_t step = sim.step_count();
    if (step % sample_steps_ == 0 || step == total_steps_) close_interval(sim);
    report_progress(sim, step == total_steps_);
  }

  void on_snapshot(const dem::Simulation& sim) override {
    if (window_open_ && !window_closed_) axial_snapshots_.push_back({sim.time_s(), axial_by_id(sim.particles())});
  }

  void on_finish(const dem::Simulation& sim) override {
    if (interval_steps_ > 0) close_interval(sim);  // a last, partial interval
  }

  // The mean force per triangle over the evaluation window (the averaged revolutions).
  std::vector<Vec3> mean_triangle_force(const dem::Simulation& sim) const {
    const auto& sums = window_closed_ ? window_end_sums_ : sim.triangle_force_sum(cell_.plowshare_mesh);
    const auto evals = window_closed_ ? window_end_evaluations_ : sim.triangle_force_evaluations();
    std::vector<Vec3> mean(sums.size(), Vec3{});
    if (window_open_ && evals > window_start_evaluations_) {
      const double inv = 1.0 / double(evals - window_start_evaluations_);
      for (std::size_t t = 0; t < sums.size(); ++t) mean[t] = (sums[t] - window_start_sums_[t]) * inv;
    }
    return mean;
  }
  const std::vector<AxialSnapshot>& axial_snapshots() const { return axial_snapshots_; }
  // Compute time of this process's part of the run.
  double wall_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count(); }
  // Of the whole run, the parts before the checkpoint it continued from included.
  double total_wall_s() const { return wall_before_ + wall_s(); }

 private:
  void close_interval(const dem::Simulation& sim) {
    const std::size_t plow = cell_.plowshare_mesh;
    const auto& sums = sim.triangle_force_sum(plow);
    const double left_now = axial_sum(sums, cell_.wings.left);
    const double right_now = axial_sum(sums, cell_.wings.right);
    const auto evals = sim.triangle_force_evaluations();
    const double per_eval = evals > evaluations_before_ ? 1.0 / double(evals - evaluations_before_) : 0.0;
    LoadSample s;
    s.time_s = time_sum_ / double(interval_steps_);
    s.rod_angle_rad = angle_sum_ / double(interval_steps_);
    s.moment_nm = moment_sum_ / double(interval_steps_);
    s.net_axial_force_n = axial_force_sum_ / double(interval_steps_);
    s.left_wing_axial_force_n = (left_now - left_before_) * per_eval;
    s.right_wing_axial_force_n = (right_now - right_before_) * per_eval;
    if (!std::isfinite(s.moment_nm) || !std::isfinite(s.net_axial_force_n) ||
        !std::isfinite(s.left_wing_axial_force_n) || !std::isfinite(s.right_wing_axial_force_n)) {
      throw std::runtime_error("the simulation diverged (non-finite plowshare load) at t = " +
                               std::to_string(sim.time_s()) + " s");
    }
    rec_.history.push_back(s);
    left_before_ = left_now;
    right_before_ = right_now;
    evaluations_before_ = evals;
    moment_sum_ = axial_force_sum_ = angle_sum_ = time_sum_ = 0.0;
    interval_steps_ = 0;

    const long long tops = tops_before(sim.mesh_angle_rad(plow));
    if (window_open_) mark_engaged(sim.particles(), plow, engaged_);
    if (tops > last_tops_ && sim.time_s() >= cell_.ramp_end_time_s) {
      std::vector<double> now = axial_by_id(sim.particles());
      if (window_open_) {
        if (!window_closed_) rec_.passes.push_back(pass_axial_displacement(pass_start_, now, engaged_));
        // The force map and the snapshots cover the revolutions the metrics average.
        if (!window_closed_ && rs_.revolutions > 0 && rec_.passes.size() >= std::size_t(rs_.revolutions)) {
          window_closed_ = true;
          window_end_sums_ = sums;
          window_end_evaluations_ = evals;
        }
      } else {
        window_open_ = true;
        window_start_sums_ = sums;
        window_start_evaluations_ = evals;
      }
      pass_start_ = std::move(now);
      engaged_.assign(pass_start_.size(), 0);
    }
    last_tops_ = tops;
  }

  void report_progress(const dem::Simulation& sim, bool last) {
    if (!rs_.progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (!last && std::chrono::duration<double>(now - last_report_).count() < rs_.progress_every_wall_s) return;
    last_report_ = now;
    const double wall = std::chrono::duration<double>(now - started_).count();
    const double done = double(sim.step_count() - steps_at_start_);  // by this process
    CellProgress p;
    p.simulated_time_s = sim.time_s();
    p.end_time_s = rs_.end_time_s;
    p.particles = sim.particles().size();
    p.particle_steps_per_s = wall > 0.0 ? done * double(p.particles) / wall : 0.0;
    p.seconds_left = done > 0.0 ? wall / done * (double(total_steps_) - double(sim.step_count())) : 0.0;
    p.load_history = &rec_.history;
    rs_.progress(p);
  }

  const PlowshareCell& cell_;
  const CellRunSettings& rs_;
  const std::uint64_t sample_steps_, total_steps_;
  CellRunRecord& rec_;
  // Per-step sums over the current output interval.
  double moment_sum_ = 0.0, axial_force_sum_ = 0.0, angle_sum_ = 0.0, time_sum_ = 0.0;
  std::uint64_t interval_steps_ = 0;
  double left_before_ = 0.0, right_before_ = 0.0;
  std::uint64_t evaluations_before_ = 0;
  // Passes and the evaluation window (after the ramp, rod-up to rod-up).
  bool window_open_ = false, window_closed_ = false;
  long long last_tops_ = 0;
  std::vector<double> pass_start_;
  std::vector<std::uint8_t> engaged_;
  std::vector<AxialSnapshot> axial_snapshots_;
  std::vector<Vec3> window_start_sums_, window_end_sums_;
  std::uint64_t window_start_evaluations_ = 0, window_end_evaluations_ = 0;
  std::chrono::steady_clock::time_point started_, last_report_;
  std::uint64_t steps_at_start_ = 0;
  double wall_before_ = 0.0;
};

// A checkpoint that cannot be continued: the run starts again instead.
struct ContinuationRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};


CellRunRecord run_cell(const PlowshareCell& cell, const CellRunSettings& rs, bool continuing) {
  auto created = dem::Simulation::create(cell.settings);
  if (!created) throw std::runtime_error("the engine refused the cell: " + created.error());
  dem::Simulation sim = std::move(created).value();
  CellRunRecord rec;
  rec.warnings = cell.warnings;
  for (const auto& w : sim.warnings()) rec.warnings.push_back(w);
  rec.particles = sim.particles().size();
  rec.time_step_s = sim.time_step_s();

  dem::RunSchedule schedule;
  schedule.end_time_s = rs.end_time_s;
  schedule.sample_every_s = rs.output_interval_s;
  schedule.snapshot_every_s = rs.snapshot_interval_s;
  if (!rs.checkpoint_path.empty()) {
    schedule.checkpoint_every_s = rs.checkpoint_every_s;
    schedule.checkpoint_path = rs.checkpoint_path.string();
  }
  auto controller = dem::RunController::create(schedule);
  if (!controller) throw std::runtime_error("the cell's run schedule: " + controller.error());
  const double dt = sim.time_step_s();
  const auto sample_steps = std::max<std::uint64_t>(1, std::llround(rs.output_interval_s / dt));
  CellMeasurement measurement(cell, rs, sample_steps, dem::RunController::step_count_to(schedule, sim), rec);
  std::unique_ptr<dem::Hdf5Output> output;
  if (!rs.h5_path.empty()) {
    dem::Hdf5OutputSettings hs{rs.h5_path.string(), 50};
    hs.continue_existing = continuing;
    auto made = dem::Hdf5Output::create(hs);
    if (!made) {
      if (continuing) throw ContinuationRefused(made.error());
      throw std::runtime_error(made.error());
    }
    output = std::move(made).value();
    controller.value().add_observer(output.get());
  }
  controller.value().add_observer(&measurement);
  if (continuing) {
    dem::ErrorText refused;
    try {
      refused = controller.value().continue_from(rs.checkpoint_path.string(), sim);
    } catch (const std::exception& e) {  // a damaged file that asks for too much memory
      refused = std::string("checkpoint '") + rs.checkpoint_path.string() + "': " + e.what();
    }
    if (refused) throw ContinuationRefused(*refused);
  }
  const std::uint64_t first_step = sim.step_count();
  if (auto e = controller.value().run(sim)) {
    // Before its first step, the run failed to take up the checkpoint's observer states.
    if (continuing && sim.step_count() == first_step) throw ContinuationRefused(*e);
    throw std::runtime_error(*e);
  }
  // Closed and judged here: the results appended to it next need a complete file.
  if (output)
    if (auto e = output->close()) throw std::runtime_error(*e);
  rec.steps = sim.step_count();
  rec.wall_s = measurement.total_wall_s();
  rec.particle_steps_per_s = rec.wall_s > 0.0 ? double(rec.steps) * double(rec.particles) / rec.wall_s : 0.0;

  rec.mean_triangle_force_n = measurement.mean_triangle_force(sim);
  const auto& mesh = cell.settings.meshes[cell.plowshare_mesh];
  std::vector<std::string> names = mesh.patch_names;
  if (mesh.face_patch.empty()) names = {"unlabelled"};
  rec.patch_forces.resize(names.size());
  for (std::size_t k = 0; k < names.size(); ++k) rec.patch_forces[k].patch = names[k];
  for (std::size_t t = 0; t < rec.mean_triangle_force_n.size(); ++t) {
    const std::size_t k = mesh.face_patch.empty() ? 0 : mesh.face_patch[t];
    rec.patch_forces[k].mean_force_n += rec.mean_triangle_force_n[t];
  }

  const auto& snapshots = measurement.axial_snapshots();
  try {
    if (snapshots.size() >= 4) {
      rec.dispersion = axial_dispersion(snapshots, cell.revolution_period_s);
    } else {
      rec.dispersion_note = "fewer than four axial snapshots after the ramp";
    }
  } catch (const std::invalid_argument& e) {
    rec.dispersion_note = e.what();
  }
  return rec;
}

}  // namespace

CellRunRecord run_plowshare_cell(const PlowshareCell& cell, const CellRunSettings& rs) {
  namespace fs = std::filesystem;
  std::string refused;
  if (!rs.checkpoint_path.empty() && fs::exists(rs.checkpoint_path) && (rs.h5_path.empty() || fs::exists(rs.h5_path))) {
    try {
      return run_cell(cell, rs, true);
    } catch (const ContinuationRefused& e) {
      refused = e.what();
    }
  }
  std::error_code ignored;
  if (!rs.checkpoint_path.empty()) fs::remove(rs.checkpoint_path, ignored);  // a stale one must not be taken up later
  CellRunRecord rec = run_cell(cell, rs, false);
  if (!refused.empty()) rec.warnings.push_back("the checkpoint could not be continued (" + refused + "): the run started again");
  return rec;
}

}  // namespace plowshare::design
