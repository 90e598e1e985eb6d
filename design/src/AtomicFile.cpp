#include "design/AtomicFile.h"

#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace plowshare::design {

void write_text_atomically(const std::filesystem::path& path, const std::string& content) {
  namespace fs = std::filesystem;
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path staging = path.string() + ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(staging, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();  // the last buffer's write fails here when the disk is full
    if (!out) {
      fs::remove(staging);
      throw std::runtime_error(path.string() + ": cannot write (writing failed: is the disk full?)");
    }
  }
  fs::rename(staging, path);
}

}  // namespace plowshare::design
