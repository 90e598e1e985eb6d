#pragma once
// Placing rigid clumps: on the HCP lattice and by random sequential addition, each clump with
// a uniformly random orientation. A clump is placed as its bounding sphere (centre of mass,
// template bounding radius), so no two placed clumps can overlap whatever their orientation.
#include <cstdint>
#include <span>
#include <vector>

#include "dem/BodyStore.h"
#include "dem/ClumpTemplate.h"
#include "dem/RandomFill.h"

namespace plowshare::dem {

// Uniformly distributed orientation: four independent standard normal numbers (Box-Muller)
// normalised to a unit quaternion. The 4D normal distribution is isotropic, so the quaternion
// is uniform on the unit 3-sphere, which is the uniform (Haar) distribution of rotations.
// (Three uniform Euler angles would not be: they crowd orientations near the poles.)
Quaternion random_orientation(UniformRandom& rng);

// Copies of `prototype` at the given centres, each turned by its own random orientation drawn
// from `seed` in order (deterministic).
std::vector<ClumpSpec> clumps_at(std::span<const Vec3> centres, const ClumpSpec& prototype,
                                 std::uint64_t seed);

// Clumps on the HCP lattice of hcp_lattice(); spacing_m 0 means twice the bounding radius.
std::vector<ClumpSpec> clump_lattice(const Region& region, const ClumpTemplate& t,
                                     const ClumpSpec& prototype, double spacing_m,
                                     std::uint64_t seed);

// Random sequential addition of clumps (as bounding spheres) in settings.region, to
// settings.target_count clumps or to settings.target_mass_kg of clump mass (the radii in
// `settings` are ignored; density_kg_m3 gives the clump mass). `existing` spheres are avoided.
Result<std::vector<ClumpSpec>> random_clump_fill(const RandomFillSettings& settings,
                                                 const ClumpTemplate& t, const ClumpSpec& prototype,
                                                 std::span<const ParticleSpec> existing = {});

// Bounding spheres of clumps, for the overlap checks of later fills.
std::vector<ParticleSpec> bounding_spheres(std::span<const ClumpSpec> clumps,
                                           std::span<const ClumpTemplate> templates);

}  // namespace plowshare::dem
