#pragma once
// Results are written beside their final name and renamed into place, so an interrupted run
// leaves the previous file or the new one, never half of one.
#include <filesystem>
#include <string>

namespace plowshare::design {

void write_text_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace plowshare::design
