#pragma once
// `design-study sweep.toml`: the whole study, stage by stage: read and validate the study,
// build and check every design (designs/<name>.stl and .ply), run each in the single-plowshare
// cell (runs/<name>.h5, .json), rank them (ranking.md, ranking.csv), list the promoted
// winners (the full-mixer stage is reported as pending until it exists) and write study.json.
// A finished run whose inputs are unchanged is reused; a run interrupted in flight continues
// from its last checkpoint (fidelity.checkpoint_interval_s) when its inputs are unchanged, and
// nothing written before it is lost.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace plowshare::design {

struct StudyRunOptions {
  std::filesystem::path output_override;  // --out DIR
  bool rerun = false;                     // --rerun: ignore finished runs
  bool designs_only = false;              // --designs-only: build, check and write, no runs
  // --only NAME (repeatable): run only these designs; the others are reused when they have a
  // finished run with unchanged inputs and left out of the table when not, their runs in flight
  // kept. A long study can so be finished design by design in one output folder.
  std::vector<std::string> only;
  double progress_every_wall_s = 10.0;
};

// Exit codes: 0 complete (or the designs written with designs_only), 1 a run or the ranking
// failed, 2 invalid study or design.
int run_study(const std::filesystem::path& study_path, const StudyRunOptions& options,
              std::ostream& out, std::ostream& err);

}  // namespace plowshare::design
