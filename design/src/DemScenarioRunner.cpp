#include "design/DemScenarioRunner.h"

#include <chrono>
#include <fstream>
#include <sstream>

#include "dem/Checkpoint.h"
#include "dem/ClumpInsertion.h"
#include "dem/Hdf5Output.h"
#include "dem/Simulation.h"
#include "design/DemScenario.h"

namespace plowshare::design {

int run_dem_scenario_file(const std::string& scenario_path, const std::string& output_override,
                          std::ostream& log) {
  std::ifstream in(scenario_path);
  if (!in) {
    log << scenario_path << ": cannot read the scenario file\n";
    return 2;
  }
  std::stringstream text;
  text << in.rdbuf();
  auto parsed = parse_dem_scenario(text.str(), scenario_path, output_override);
  if (!parsed) {
    log << parsed.error() << "\n";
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
        log << scenario.random_fill_locations[k] << ": " << placed.error() << "\n";
        return 2;
      }
      settings.particles.insert(settings.particles.end(), placed.value().begin(),
                                placed.value().end());
    }
    for (const auto& fill : scenario.clump_random_fills) {
      const auto& t = settings.clump_templates[fill.prototype.template_index];
      auto placed = dem::random_clump_fill(fill.fill, t, fill.prototype, occupied());
      if (!placed) {
        log << fill.location << ": " << placed.error() << "\n";
        return 2;
      }
      settings.clumps.insert(settings.clumps.end(), placed.value().begin(), placed.value().end());
    }
  }
  auto created = dem::Simulation::create(settings);
  if (!created) {
    log << scenario_path << ": " << created.error() << "\n";
    return 2;
  }
  dem::Simulation sim = std::move(created).value();
  for (const auto& w : sim.warnings()) log << scenario_path << ": warning: " << w << "\n";
  if (!restart && !scenario.initial_contacts.empty()) {
    if (auto e = sim.seed_contacts(scenario.initial_contacts)) {
      log << scenario_path << ": insert.pair_histories: " << *e << "\n";
      return 2;
    }
    log << "starting with " << scenario.initial_contacts.size() << " pair histories\n";
  }
  if (restart) {
    if (auto e = dem::read_checkpoint(scenario.restart_from, sim)) {
      log << scenario_path << ": output.restart_from: " << *e << "\n";
      return 1;
    }
    log << "restarted from " << scenario.restart_from << " at t = " << sim.time_s() << " s\n";
  }
  auto run = dem::RunController::create(scenario.schedule);
  if (!run) {
    log << scenario_path << ": " << run.error() << "\n";
    return 2;
  }
  for (const auto& inflow : scenario.inflows) {
    auto source = dem::InflowSource::create(inflow);
    if (!source) {
      log << scenario_path << ": " << source.error() << "\n";
      return 2;
    }
    run.value().add_inflow(std::move(source).value());
  }
  auto output = dem::Hdf5Output::create({scenario.output_path, scenario.flush_every_samples});
  if (!output) {
    log << scenario_path << ": output.file: " << output.error() << "\n";
    return 1;
  }
  run.value().add_observer(output.value().get());
  log << "dem: " << sim.particles().size() << " particles (" << sim.bodies().size() << " clumps), dt " << sim.time_step_s()
      << " s, until t = " << scenario.schedule.end_time_s << " s, " << sim.threads()
      << " threads at most -> " << scenario.output_path << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  if (auto e = run.value().run(sim)) {
    log << scenario_path << ": " << *e << "\n";
    return 1;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  log << "dem: done, " << sim.step_count() << " steps, " << sim.particles().size()
      << " particles, " << secs << " s wall\n";
  return 0;
}

}  // namespace plowshare::design
