#include "design/DemScenarioRunner.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/Checkpoint.h"
#include "dem/ClumpInsertion.h"
#include "dem/Hdf5Output.h"
#include "dem/Simulation.h"
#include "design/DemScenario.h"
#include "design/OutputLock.h"

namespace plowshare::design {

int run_dem_scenario_file(const std::string& scenario_path, const std::string& output_override,
                          std::ostream& log, std::ostream& err) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(scenario_path, ec)) {
    err << scenario_path << ": is a folder; expected a scenario file (.toml)\n";
    return 2;
  }
  std::ifstream in(scenario_path);
  if (!in) {
    err << scenario_path << ": cannot read the scenario file\n";
    return 2;
  }
  std::stringstream text;
  text << in.rdbuf();
  auto parsed = parse_dem_scenario(text.str(), scenario_path, output_override);
  if (!parsed) {
    err << parsed.error() << "\n";
    return 2;
  }
  DemScenario scenario = std::move(parsed).value();
  dem::SimulationSettings settings = scenario.simulation;
  const bool restart = !scenario.restart_from.empty();
  if (!restart) {
    for (const auto& fill : scenario.lattice_fills) {
      for (const auto& x : dem::hcp_lattice(fill.region, fill.spacing_m, fill.particle.radius_m)) {
        dem::ParticleSpec p = fill.particle;
        p.position_m = x;
        settings.particles.push_back(p);
      }
    }
    for (const auto& fill : scenario.clump_lattice_fills) {
      const auto& t = settings.clump_templates[fill.prototype.template_index];
      auto placed = dem::clump_lattice(fill.region, t, fill.prototype, fill.spacing_m, fill.seed);
      settings.clumps.insert(settings.clumps.end(), placed.begin(), placed.end());
    }
    // Later fills avoid the spheres and the clumps' bounding spheres placed so far.
    auto occupied = [&] {
      auto o = dem::bounding_spheres(settings.clumps, settings.clump_templates);
      o.insert(o.end(), settings.particles.begin(), settings.particles.end());
      return o;
    };
    for (std::size_t k = 0; k < scenario.random_fills.size(); ++k) {
      auto placed = dem::random_fill(scenario.random_fills[k], occupied());
      if (!placed) {
        err << scenario.random_fill_locations[k] << ": " << placed.error() << "\n";
        return 2;
      }
      settings.particles.insert(settings.particles.end(), placed.value().begin(),
                                placed.value().end());
    }
    for (const auto& fill : scenario.clump_random_fills) {
      const auto& t = settings.clump_templates[fill.prototype.template_index];
      auto placed = dem::random_clump_fill(fill.fill, t, fill.prototype, occupied());
      if (!placed) {
        err << fill.location << ": " << placed.error() << "\n";
        return 2;
      }
      settings.clumps.insert(settings.clumps.end(), placed.value().begin(), placed.value().end());
    }
  }
  auto created = dem::Simulation::create(settings);
  if (!created) {
    err << scenario_path << ": " << created.error() << "\n";
    return 2;
  }
  dem::Simulation sim = std::move(created).value();
  for (const auto& w : sim.warnings()) log << scenario_path << ": warning: " << w << "\n";
  if (!restart && !scenario.initial_contacts.empty()) {
    if (auto e = sim.seed_contacts(scenario.initial_contacts)) {
      err << scenario_path << ": insert.pair_histories: " << *e << "\n";
      return 2;
    }
    log << "starting with " << scenario.initial_contacts.size() << " pair histories\n";
  }
  if (restart) {
    if (auto e = dem::read_checkpoint(scenario.restart_from, sim)) {
      err << scenario_path << ": output.restart_from: " << *e << "\n";
      return 1;
    }
    log << "restarted from " << scenario.restart_from << " at t = " << sim.time_s() << " s\n";
  }
  auto run = dem::RunController::create(scenario.schedule);
  if (!run) {
    err << scenario_path << ": " << run.error() << "\n";
    return 2;
  }
  for (const auto& inflow : scenario.inflows) {
    auto source = dem::InflowSource::create(inflow);
    if (!source) {
      err << scenario_path << ": " << source.error() << "\n";
      return 2;
    }
    run.value().add_inflow(std::move(source).value());
  }
  const fs::path final_h5 = scenario.output_path;
  const fs::path folder = final_h5.has_parent_path() ? final_h5.parent_path() : fs::path(".");
  if (const auto problem = prepare_output_folder(folder)) {
    err << scenario_path << ": output.file: " << *problem << "\n";
    return 2;
  }
  if (fs::is_directory(final_h5, ec)) {
    err << scenario_path << ": output.file: " << final_h5.string() << " is a folder; expected a .h5 file to write\n";
    return 2;
  }
  std::string lock_refusal;
  const auto lock = OutputLock::acquire(folder / ("." + final_h5.filename().string() + ".lock"), lock_refusal);
  if (!lock) {
    err << scenario_path << ": output.file: " << lock_refusal << "\n";
    return 2;
  }
  const fs::path staging = folder / ("." + final_h5.stem().string() + ".inflight");
  fs::remove_all(staging, ec);
  if (const auto problem = prepare_output_folder(staging)) {
    err << scenario_path << ": output.file: " << *problem << "\n";
    return 2;
  }
  const fs::path staged_h5 = staging / final_h5.filename();
  auto output = dem::Hdf5Output::create({staged_h5.string(), scenario.flush_every_samples});
  if (!output) {
    err << scenario_path << ": output.file: " << output.error() << "\n";
    return 1;
  }
  run.value().add_observer(output.value().get());
  log << "dem: " << sim.particles().size() << " particles (" << sim.bodies().size() << " clumps), dt " << sim.time_step_s()
      << " s, until t = " << scenario.schedule.end_time_s << " s, " << sim.threads()
      << " threads at most -> " << scenario.output_path << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  auto failed = dem::ErrorText(run.value().run(sim));
  // Closed before it is judged: a file that cannot be closed is not complete.
  auto closed = output.value()->close();
  if (!failed && closed) failed = "output.file: " + *closed;  // close() returns any earlier write failure too
  output.value().reset();
  if (failed) {
    // What the run wrote is kept for a look, apart from any complete file of an earlier run.
    fs::path kept = final_h5;
    kept.replace_extension(".failed.h5");
    fs::rename(staged_h5, kept, ec);
    fs::remove_all(staging, ec);
    err << scenario_path << ": the run failed: " << *failed << "\n";
    if (fs::exists(kept)) err << "  what it wrote until then: " << kept.string() << "\n";
    return 1;
  }
  // The results file first, its XDMF view after it: a view never points at a missing file.
  fs::path staged_xdmf = staged_h5;
  staged_xdmf.replace_extension(".xdmf");
  for (const fs::path& staged : {staged_h5, staged_xdmf}) {
    if (!fs::exists(staged, ec)) continue;
    fs::rename(staged, folder / staged.filename(), ec);
    if (ec) {
      err << scenario_path << ": output.file: cannot move " << staged.filename().string() << " into "
          << folder.string() << " (" << ec.message() << "); the finished run is in " << staging.string() << "\n";
      return 1;
    }
  }
  fs::remove_all(staging, ec);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  log << "dem: done, " << sim.step_count() << " steps, " << sim.particles().size()
      << " particles, " << secs << " s wall\n";
  return 0;
}

}  // namespace plowshare::design
