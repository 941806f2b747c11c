// A process that a test or a benchmark starts: spawned with posix_spawn, its
// stdout and stderr into a log file (or inherited), and SIGKILLed and reaped
// when the object goes, so no process outlives its test even when an
// assertion fails. The one child-process helper of tests/ and benchmarks/.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fahv::testing {

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;

  /// Starts argv[0] (a path) with argv. With a `log` path, stdout and stderr
  /// go there (truncated first); without one they are inherited.
  ChildProcess(std::string name, const std::vector<std::string>& argv,
               std::filesystem::path log = {})
      : name_(std::move(name)), log_(std::move(log)) {
    if (argv.empty())
      throw std::invalid_argument("ChildProcess " + name_ + ": empty command line.");
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (!log_.empty()) {
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    }
    const int rc = ::posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      pid_ = -1;
      throw std::runtime_error("ChildProcess " + name_ + ": cannot start " + argv[0] + ": " +
                               std::strerror(rc) + ".");
    }
  }
  ~ChildProcess() { kill_and_reap(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  const std::filesystem::path& log() const { return log_; }

  /// Reaps the process if it has ended; true while it runs.
  bool running() {
    poll();
    return !exit_code_.has_value();
  }
  /// Exit status, or 128 + signal number when a signal ended it; nullopt while it runs.
  std::optional<int> exit_code() {
    poll();
    return exit_code_;
  }
  /// When running() first saw it ended (valid once exit_code() has a value).
  Clock::time_point ended_at() const { return ended_at_; }

  void signal(int sig) {
    if (running()) ::kill(pid_, sig);
  }
  /// The exit code once it ended, or nullopt if it still runs after `timeout`.
  std::optional<int> wait_for(std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (running()) {
      if (Clock::now() >= deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return exit_code_;
  }
  /// SIGKILL unless it ended already, then reap; returns the exit code.
  int kill_and_reap() {
    if (pid_ <= 0) return -1;
    if (running()) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      record(status);
    }
    return *exit_code_;
  }

  std::string log_text() const {
    std::ifstream in(log_);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

 private:
  void poll() {
    if (pid_ <= 0 || exit_code_) return;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) record(status);
  }
  void record(int status) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    ended_at_ = Clock::now();
  }

  std::string name_;
  std::filesystem::path log_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  Clock::time_point ended_at_{};
};

}  // namespace fahv::testing
