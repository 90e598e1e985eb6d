#pragma once
// report.html in a study's output folder, drawn from the files the study wrote there
// (design/report), written atomically. The study refreshes it whenever a design finishes;
// `design-study report FOLDER` rebuilds it from the files alone.
#include <filesystem>
#include <optional>
#include <string>

namespace plowshare::design {

// The error, naming the file, when the folder's files cannot be read or the report cannot be
// written; nothing when FOLDER/report.html was written.
std::optional<std::string> write_study_report(const std::filesystem::path& folder);

}  // namespace plowshare::design
