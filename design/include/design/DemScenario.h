#pragma once

#include <string>
#include <vector>

#include "dem/ContactHistoryStore.h"
#include "dem/HcpLatticeSampler.h"
#include "dem/InflowSource.h"
#include "dem/RandomFill.h"
#include "dem/Result.h"
#include "dem/RunController.h"
#include "dem/SimulationSettings.h"

namespace plowshare::design {

// A lattice fill resolved from a scenario's [[insert]] kind = "hcp".
struct DemLatticeFill {
  dem::Region region;
  double spacing_m = 0.0;
  dem::ParticleSpec particle;  // radius, material, velocity
};

// Clump fills resolved from [[insert]] with a clump_template: the prototype carries the
// template index, material, family and velocity; orientations are drawn from the seed.
struct DemClumpLatticeFill {
  dem::Region region;
  double spacing_m = 0.0;  // 0: twice the template's bounding radius
  dem::ClumpSpec prototype;
  std::uint64_t seed = 1;
};
struct DemClumpRandomFill {
  dem::RandomFillSettings fill;  // region, count or mass, density, gap, seed, velocity
  dem::ClumpSpec prototype;
  std::string location;          // "file:line: insert[i]" for run-time errors
};

// Everything a DEM scenario file says, in engine terms.
struct DemScenario {
  dem::SimulationSettings simulation;  // explicit particles included
  std::vector<DemLatticeFill> lattice_fills;
  std::vector<dem::RandomFillSettings> random_fills;
  std::vector<std::string> random_fill_locations;  // "file:line: insert[i]" for run-time errors
  std::vector<dem::InflowSettings> inflows;
  std::vector<DemClumpLatticeFill> clump_lattice_fills;
  std::vector<DemClumpRandomFill> clump_random_fills;
  dem::RunSchedule schedule;
  std::string output_path;
  unsigned flush_every_samples = 50;
  // [simulation] max_particles: a lattice fill that would place more is refused before any
  // memory is taken for it (its count is estimated from the region's volume).
  double max_particles = 1e7;
  std::string restart_from;  // checkpoint to continue from, empty for a fresh run
  // Pair histories to start from ([[insert]] kind = "lammps_data", pair_histories).
  std::vector<dem::KeyedContact> initial_contacts;
};

// Parses scenario text; `source_name` is used in messages ("file:line: key: problem").
dem::Result<DemScenario> parse_dem_scenario(const std::string& text,
                                            const std::string& source_name,
                                            const std::string& output_override);

}  // namespace plowshare::design
