#include "dem/TimeSeriesRecorder.h"

#include "dem/Simulation.h"

namespace plowshare::dem {

void TimeSeriesRecorder::on_sample(const Simulation& sim) {
  const EnergyReport e = sim.energies();
  samples_.push_back({sim.time_s(), e.translational_j, e.rotational_j, sim.particles().size(),
                      sim.particle_contacts(), sim.wall_contacts(), sim.wall_loads()});
}

}  // namespace plowshare::dem
