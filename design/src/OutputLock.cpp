#include "design/OutputLock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace plowshare::design {

namespace fs = std::filesystem;

std::optional<OutputLock> OutputLock::acquire(const fs::path& lock_file, std::string& why_not) {
  const int fd = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    why_not = lock_file.string() + ": cannot create the lock file (" + std::strerror(errno) + ")";
    return std::nullopt;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK) {
      why_not = lock_file.string() + ": cannot lock (" + std::strerror(errno) + ")";
      ::close(fd);
      return std::nullopt;
    }
    char pid[32] = {};
    const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
    why_not = lock_file.parent_path().string() + " is in use by another design-study" +
              (n > 0 ? " (process " + std::string(pid, std::size_t(n)) + ")" : std::string()) +
              ": wait for it to end, or give another --out";
    ::close(fd);
    return std::nullopt;
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) < 0) {
    // The pid is only for the message of a refused second run; the lock holds without it.
  }
  return OutputLock(fd);
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

OutputLock::OutputLock(OutputLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

std::optional<std::string> prepare_output_folder(const fs::path& folder) {
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    return folder.string() + " exists and is not a folder: give another output folder";
  fs::create_directories(folder, ec);
  if (ec) return folder.string() + ": cannot create the folder (" + ec.message() + ")";
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    return folder.string() + ": cannot write into the folder (" + std::strerror(errno) + ")";
  return std::nullopt;
}

}  // namespace plowshare::design
