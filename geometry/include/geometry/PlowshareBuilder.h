#pragma once
// Builds the closed, labelled triangle mesh of one plowshare in the shaft frame (rod along +x,
// blade centred at y = 0). Patch labels: left_face, right_face, nose, rear_surface, lobe_left,
// lobe_right (the working surface), back, edge, bottom, rod. "left" is the -y side.
#include <string>
#include <vector>

#include "geometry/PlowshareParameters.h"
#include "geometry/TriangleMesh.h"

namespace plowshare::geometry {

// Validates the parameters first; throws GeometryError naming the parameter on refusal.
TriangleMesh build_plowshare(const PlowshareParameters& parameters);

// The patches that push powder: the front faces of the wings, nose, rear surface and lobes.
const std::vector<std::string>& working_patch_names();
bool is_working_patch(const std::string& patch_name);

}  // namespace plowshare::geometry
