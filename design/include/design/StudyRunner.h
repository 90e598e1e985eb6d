#pragma once
// `design-study sweep.toml`: the whole study, stage by stage. Today it runs the stages that
// exist (read and validate the study, build and check every design, write its STL and PLY,
// write study.json) and reports the simulation stage as not available, without inventing
// results.
#include <filesystem>
#include <ostream>

namespace plowshare::design {

struct StudyRunOptions {
  std::filesystem::path output_override;  // --out DIR
};

// Exit codes: 0 complete, 2 invalid study or design, 4 stopped before the simulations because
// the engine cannot run them yet.
int run_study(const std::filesystem::path& study_path, const StudyRunOptions& options,
              std::ostream& out, std::ostream& err);

}  // namespace plowshare::design
