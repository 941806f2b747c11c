// Processes started by an e2e test: each with its output in a log file, all
// killed (SIGKILL) and reaped when the group goes out of scope, so no process
// outlives its test even when an assertion fails.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fahv::e2e {

inline std::filesystem::path fresh_dir(const std::string& name) {
  std::random_device rd;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fahv_e2e_" + name + "_" + std::to_string(::getpid()) + "_" +
                    std::to_string(rd() % 100000));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string bin(const std::string& rel) { return std::string(FAHV_BINARY_DIR) + "/" + rel; }

class ProcessGroup {
 public:
  struct Proc {
    std::string name;
    pid_t pid = -1;
    std::filesystem::path log;
    bool done = false;
    int exit_code = -1;  ///< exit status, or 128 + signal
    std::chrono::steady_clock::time_point ended;
  };

  explicit ProcessGroup(std::filesystem::path log_dir) : log_dir_(std::move(log_dir)) {}
  ~ProcessGroup() { kill_all(SIGKILL); }
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  /// Starts argv[0] with stdout and stderr into <log_dir>/<name>.log.
  std::size_t start(const std::string& name, const std::vector<std::string>& argv) {
    Proc p;
    p.name = name;
    p.log = log_dir_ / (name + ".log");
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, p.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int rc = posix_spawn(&p.pid, args[0], &fa, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
    procs_.push_back(p);
    return procs_.size() - 1;
  }

  Proc& operator[](std::size_t i) { return procs_[i]; }

  /// Reaps whatever has ended; returns true if every process has.
  bool poll() {
    bool all = true;
    for (auto& p : procs_) {
      if (p.done) continue;
      int status = 0;
      const pid_t r = ::waitpid(p.pid, &status, WNOHANG);
      if (r == p.pid) {
        p.done = true;
        p.ended = std::chrono::steady_clock::now();
        p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      } else {
        all = false;
      }
    }
    return all;
  }

  /// Waits until all have ended or the timeout elapsed; true if all ended.
  bool wait_all(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!poll()) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  void kill(std::size_t i, int sig) {
    if (!procs_[i].done) ::kill(procs_[i].pid, sig);
  }

  void kill_all(int sig) {
    for (auto& p : procs_) {
      if (!p.done) {
        ::kill(p.pid, sig);
        int status = 0;
        ::waitpid(p.pid, &status, 0);
        p.done = true;
      }
    }
  }

  std::string log(std::size_t i) const { return read_file(procs_[i].log); }

 private:
  std::filesystem::path log_dir_;
  std::vector<Proc> procs_;
};

}  // namespace fahv::e2e
