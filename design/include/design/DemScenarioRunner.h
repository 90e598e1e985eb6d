#pragma once

#include <ostream>
#include <string>

namespace plowshare::design {

// `design-study dem scenario.toml`: reads a generic DEM scenario (docs/dem-scenario.md), runs it
// and writes HDF5 + XDMF output. output_override (may be empty) replaces [output] file: a path
// ending in .h5 is the file, anything else a folder that receives <scenario name>.h5.
// Returns a process exit code: 0 success, 2 invalid scenario (message names file, line, key),
// 1 failure while running. Progress goes to `log`, errors to `err`.
//
// The files are written into a staging folder beside them (.<name>.inflight/) and moved into
// place when the run has finished and the file is closed: a run that fails or is killed never
// destroys a complete earlier file. A run that fails leaves what it wrote as <name>.failed.h5.
// A second run on the same output is refused while the first runs (.<name>.lock beside it).
int run_dem_scenario_file(const std::string& scenario_path, const std::string& output_override,
                          std::ostream& log, std::ostream& err);
inline int run_dem_scenario_file(const std::string& scenario_path, const std::string& output_override,
                                 std::ostream& log) {
  return run_dem_scenario_file(scenario_path, output_override, log, log);
}

}  // namespace plowshare::design
