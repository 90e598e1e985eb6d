#pragma once
// One writer per output: an exclusive lock on a lock file beside what a command writes, held
// while it runs. The kernel drops it when the process ends, however it ends (kill -9 included),
// so a stale lock never blocks the next run.
#include <filesystem>
#include <optional>
#include <string>

namespace plowshare::design {

class OutputLock {
 public:
  // The lock, or the reason it cannot be had (another process holds it: its pid is named).
  static std::optional<OutputLock> acquire(const std::filesystem::path& lock_file, std::string& why_not);
  ~OutputLock();
  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&&) = delete;
  OutputLock(const OutputLock&) = delete;

 private:
  explicit OutputLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// Creates each folder (with its parents) and checks it is a folder it can write into; the
// problem, naming the path, when one is not.
std::optional<std::string> prepare_output_folder(const std::filesystem::path& folder);

}  // namespace plowshare::design
