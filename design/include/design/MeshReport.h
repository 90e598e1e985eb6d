#pragma once
// What `design-study inspect` and `design-study geometry` print about a mesh: its metrics and
// validity checks, as an aligned table or as one JSON object (keys carry their units).
#include <ostream>
#include <string>
#include <vector>

#include "geometry/MeshCheck.h"
#include "geometry/MeshMetrics.h"

namespace plowshare::design {

struct MeshReport {
  std::string source;  // file name or design name
  geometry::MeshMetrics metrics;
  geometry::MeshCheckReport checks;
  std::vector<std::string> repairs;
  std::vector<std::string> warnings;
};

MeshReport make_mesh_report(const std::string& source, const geometry::TriangleMesh& mesh);
void print_mesh_report_table(const MeshReport& report, std::ostream& out);
std::string mesh_report_json(const MeshReport& report);  // one JSON object, pretty printed

}  // namespace plowshare::design
