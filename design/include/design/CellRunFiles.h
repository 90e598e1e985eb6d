#pragma once
// What a finished cell run leaves in runs/: <name>.h5 (the engine's time series and snapshots,
// plus /metrics and /force_map added here), <name>.forcemap.xdmf (the blade coloured by its
// mean particle force, for ParaView) and <name>.json, the run record that makes a re-run of the
// study reuse the run. The record is written last and atomically, so it exists only for a
// complete run; it carries the hash of every input that can change the run's result.
#include <filesystem>
#include <optional>
#include <string>

#include "design/PlowshareCell.h"
#include "design/PlowshareCellRun.h"
#include "design/PlowshareLoadMetrics.h"
#include "geometry/TriangleMesh.h"

namespace plowshare::design {

// Bump when the engine's physics or the cell run's sampling change in a way the inputs do not
// show: every finished run is then done again instead of reused.
// 3: the hash takes the engine's set-up digests (every earlier run is done again).
inline constexpr int kCellRunRevision = 3;

// 16 hex digits (FNV-1a, 64 bit) over the mesh (vertices, triangles, labels), the material,
// the cell, the fidelity (revolutions averaged included: the force map covers them), the
// scenario as built (initial grains, materials, walls, and the engine's set-up digests of
// dem/SetupDigest.h: models, pair coefficients, meshes and their motion) and the software
// version and kCellRunRevision. Threads are left out: they change the summation order, not the physics.
std::string cell_input_hash(const geometry::TriangleMesh& blade, const PlowshareCellInput& input,
                            const PlowshareCell& cell);

void write_run_record(const std::filesystem::path& path, const std::string& input_hash,
                      const CellRunRecord& record);
// The record when the file exists, parses and carries this hash; nothing otherwise.
std::optional<CellRunRecord> read_run_record(const std::filesystem::path& path,
                                             const std::string& input_hash);

// Whether a finished run's HDF5 file opens and holds the groups append_run_results writes last
// (a file cut short or damaged after its record was written does not).
bool complete_run_file(const std::filesystem::path& h5_path);

// Appends /metrics (load history, per-revolution metrics, passes) and /force_map (rest-frame
// blade mesh with the mean force per triangle) to the run's HDF5 file and writes the force
// map's XDMF beside it. Throws std::runtime_error naming the file.
void append_run_results(const std::filesystem::path& h5_path, const PlowshareCell& cell,
                        const CellRunRecord& record, const PlowshareLoadSummary& summary);

}  // namespace plowshare::design
