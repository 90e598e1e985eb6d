#pragma once
// `design-study geometry`: builds a plowshare from a preset and overrides, checks it and writes
// it for CAD.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace plowshare::design {

struct GeometryRequest {
  std::string preset = "original";
  std::vector<std::string> assignments;  // "name=value" overrides
  std::filesystem::path out;             // format from the extension
  bool ascii = false;                    // ASCII STL / PLY instead of binary
  bool all_presets = false;              // every preset into out_dir as STL and labelled PLY
  bool mixer = false;                    // every part of the full mixer into out_dir
  std::filesystem::path out_dir;
  bool json = false;
};

int run_geometry_command(const GeometryRequest& request, std::ostream& out, std::ostream& err);
// The parameter table, with the values of a preset.
void print_parameter_table(const std::string& preset, std::ostream& out);

// `design-study inspect mesh.stl [--json]`.
int run_inspect_command(const std::filesystem::path& mesh_path, bool json, std::ostream& out,
                        std::ostream& err);

}  // namespace plowshare::design
