#pragma once
// Runs the real design-study binary in a process of its own, as a user would: its exit, its
// signal, its output, and a wall-time limit after which it is killed (and said to have hung).
// Optional limits for fault tests: a file-size limit (writes past it fail with EFBIG, as on a
// full disk; SIGXFSZ is ignored so that the write fails instead of killing the process) and
// extra environment variables.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace plowshare::test {

struct CommandOutcome {
  bool exited = false;  // false: killed by a signal (or by the time limit)
  int exit_code = -1;
  int signal = 0;
  bool hung = false;  // still running at the limit
  std::string out, err;
};

struct CommandLimits {
  double wall_s = 120.0;
  long file_size_bytes = -1;  // -1: none
  std::vector<std::string> environment;  // NAME=VALUE added to the parent's
};

inline std::string design_study_binary() { return std::string(PLOWSHARE_BINARY_DIR) + "/design-study"; }

inline CommandOutcome run_design_study(const std::vector<std::string>& args, const std::filesystem::path& folder,
                                       const CommandLimits& limits = {}) {
  namespace fs = std::filesystem;
  const std::string binary = design_study_binary();
  const fs::path out_file = folder / ".command.out", err_file = folder / ".command.err";
  std::vector<std::string> argv_text = {binary};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text = limits.environment;
  for (char** e = environ; *e; ++e) env_text.push_back(*e);
  std::vector<char*> env;
  for (auto& e : env_text) env.push_back(e.data());
  env.push_back(nullptr);
  const std::string out_path = out_file.string(), err_path = err_file.string(), cwd = folder.string();

  const pid_t child = fork();
  if (child == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(126);
    const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = open("/dev/null", O_RDONLY);
    dup2(null, 0);
    dup2(out, 1);
    dup2(err, 2);
    close(null), close(out), close(err);
    if (limits.file_size_bytes >= 0) {
      signal(SIGXFSZ, SIG_IGN);
      // The limit applies to every file the command writes, its stdout and stderr files too:
      // the tests' limits are far above what a command says there.
      const rlimit r{rlim_t(limits.file_size_bytes), rlim_t(limits.file_size_bytes)};
      setrlimit(RLIMIT_FSIZE, &r);
    }
    execve(binary.c_str(), argv.data(), env.data());
    _exit(127);
  }
  CommandOutcome o;
  if (child < 0) {
    o.err = "fork failed: " + std::string(std::strerror(errno));
    return o;  // neither exited nor signalled: every expectation on it fails
  }
  int status = 0;
  const auto started = std::chrono::steady_clock::now();
  for (;;) {
    if (waitpid(child, &status, WNOHANG) == child) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > limits.wall_s) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      o.hung = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  o.exited = WIFEXITED(status);
  o.exit_code = o.exited ? WEXITSTATUS(status) : -1;
  o.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  o.out = slurp(out_file);
  o.err = slurp(err_file);
  fs::remove(out_file);
  fs::remove(err_file);
  return o;
}

}  // namespace plowshare::test
