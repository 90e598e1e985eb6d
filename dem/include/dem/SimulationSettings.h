#pragma once

#include <vector>

#include "dem/BodyStore.h"
#include "dem/ClumpTemplate.h"
#include "dem/ContactModelSettings.h"
#include "dem/Material.h"
#include "dem/MeshWall.h"
#include "dem/ParticleStore.h"
#include "dem/Vec3.h"
#include "dem/WallSettings.h"

namespace plowshare::dem {

// What the engine's arrays take per sphere in a settled bed, for estimates before a large
// set-up is built (measured 670-672 B at 500 000 spheres: docs/dem-engine.md).
inline constexpr double kEstimatedBytesPerSphere = 700.0;

// Plain aggregate describing a run; Simulation::create validates it.
struct SimulationSettings {
  std::vector<Material> materials;
  std::vector<PairProperties> particle_pairs;  // explicit particle-particle coefficients
  std::vector<PairProperties> wall_pairs;      // material_a: particle, material_b: wall
  ContactModelSettings models;
  std::vector<WallSettings> walls;
  std::vector<MeshWallSettings> meshes;  // triangle-mesh walls; wall_pairs give their coefficients
  std::vector<ParticleSpec> particles;
  // Rigid clumps: templates (make_clump_template, corn_starch_clump) and the clumps placed at
  // the start; more can be added with Simulation::add_clumps.
  std::vector<ClumpTemplate> clump_templates;
  std::vector<ClumpSpec> clumps;
  Vec3 gravity_m_s2{0.0, 0.0, -9.81};
  double time_step_s = 0.0;             // 0: use the recommended step
  double max_impact_speed_m_s = 1.0;    // for the Hertz-time criterion of the step
  double skin_m = 0.0;                  // 0: half the largest radius
  // Radii expected later (inflow): used for the step and neighbour cut-offs; 0 = none.
  double expected_min_radius_m = 0.0;
  double expected_max_radius_m = 0.0;
  int threads = 0;                      // 0: OpenMP default
  // Fewer threads are used while there are fewer particles than this per thread.
  std::size_t min_particles_per_thread = 2000;
  double start_time_s = 0.0;
  // Keep Simulation::energy_ledger(): a few more operations per contact.
  bool energy_ledger = false;
  // Skip the mesh search for spheres that a screen found out of a mesh's reach (at each
  // neighbour rebuild, and again whenever a moving mesh has shifted by a skin since). The
  // results are the same bits either way; false only to check that.
  bool screen_mesh_spheres = true;
};

}  // namespace plowshare::dem
