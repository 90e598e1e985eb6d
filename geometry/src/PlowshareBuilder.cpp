#include "geometry/PlowshareBuilder.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "BladeLayout.h"
#include "geometry/CanonicalMesh.h"
#include "DevelopedSlab.h"
#include "MeshRepair.h"
#include "MeshUnion.h"
#include "SupportRod.h"
#include "geometry/PlowshareParameterTable.h"

namespace plowshare::geometry {

const std::vector<std::string>& working_patch_names() {
  static const std::vector<std::string> names = {"left_face",    "right_face", "nose",
                                                 "rear_surface", "lobe_left",  "lobe_right"};
  return names;
}

bool is_working_patch(const std::string& patch_name) {
  const auto& w = working_patch_names();
  return std::find(w.begin(), w.end(), patch_name) != w.end();
}

TriangleMesh build_plowshare(const PlowshareParameters& p) {
  validate_plowshare_parameters(p);
  const detail::BladeLayout layout(p);
  std::vector<TriangleMesh> parts;
  parts.push_back(detail::build_developed_slab(layout.blade_slab()));
  parts.push_back(detail::build_support_rod(p, layout));
  if (p.bottom_surface) parts.push_back(detail::build_developed_slab(layout.bottom_slab()));
  // The exact union is rounded to doubles; points that the rounding brings within nanometres
  // of each other (where a rod face passes through a slab vertex) are merged here.
  std::vector<std::string> repairs;
  return canonical_mesh(detail::repair_triangle_soup(detail::union_of_solids(parts), "plowshare", repairs));
}

}  // namespace plowshare::geometry
