#pragma once
// A rigid particle made of overlapping spheres. Its mass properties are those of the union of
// the spheres, overlaps counted once, found by integrating over a fine grid; the members are
// then expressed in the principal frame (origin at the centre of mass, axes along the
// principal axes), so that the body-frame inertia tensor is diagonal.
#include <string>
#include <vector>

#include "dem/Quaternion.h"
#include "dem/Result.h"
#include "dem/Vec3.h"

namespace plowshare::dem {

struct ClumpSphere {
  Vec3 centre_m;
  double radius_m = 0.0;
};

struct ClumpTemplate {
  std::string name;
  std::vector<ClumpSphere> members;  // in the principal frame
  double volume_m3 = 0.0;
  Vec3 principal_moments_m5;         // inertia per unit density about the principal axes
  double bounding_radius_m = 0.0;    // farthest member surface from the centre of mass
  // The input frame's pose in the principal frame: input point p is at
  // to_principal.rotate(p - input_centre_of_mass_m) in the principal frame.
  Vec3 input_centre_of_mass_m;
  Quaternion to_principal;

  double mass_kg(double density_kg_m3) const { return density_kg_m3 * volume_m3; }
};

// cells_across: grid resolution over the bounding box's longest side (the volume error falls
// as its square; 200 gives about 1e-4 for a sphere).
Result<ClumpTemplate> make_clump_template(std::string name, std::vector<ClumpSphere> spheres,
                                          int cells_across = 200);

// The paper's corn starch grain (Fig. 6): a central sphere and ten spheres on its surface,
// diameter ratio 3/8, centres on a sphere of 13/10 the central radius, spread as the minimum
// of a Coulomb energy on that sphere (a Thomson configuration, deterministic start), scaled so
// that the two farthest member surface points are `largest_extent_m` apart (1.7 mm in the
// shear cell, 4 mm at the mixers' 2 mm radius).
Result<ClumpTemplate> corn_starch_clump(double largest_extent_m, int cells_across = 160);

}  // namespace plowshare::dem
