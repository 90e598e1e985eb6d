#pragma once

#include <ostream>
#include <string>

namespace plowshare::design {

// `design-study dem scenario.toml`: reads a generic DEM scenario (docs/dem-scenario.md), runs it
// and writes HDF5 + XDMF output. output_override (may be empty) replaces [output] file: a path
// ending in .h5 is the file, anything else a folder that receives <scenario name>.h5.
// Returns a process exit code: 0 success, 2 invalid scenario (message names file, line, key),
// 1 failure while running.
int run_dem_scenario_file(const std::string& scenario_path, const std::string& output_override,
                          std::ostream& log);

}  // namespace plowshare::design
