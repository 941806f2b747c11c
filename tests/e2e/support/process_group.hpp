// Processes started by an e2e test: each with its output in a log file, all
// killed (SIGKILL) and reaped when the group goes out of scope, so no process
// outlives its test even when an assertion fails.
#pragma once

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"

namespace fahv::e2e {

inline std::filesystem::path fresh_dir(const std::string& name) {
  std::random_device rd;
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("fahv_e2e_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(rd() % 100000));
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

inline std::string bin(const std::string& rel) {
  return std::string(FAHV_BINARY_DIR) + "/" + rel;
}

class ProcessGroup {
 public:
  using Child = fahv::testing::ChildProcess;

  explicit ProcessGroup(std::filesystem::path log_dir) : log_dir_(std::move(log_dir)) {}
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  /// Starts argv[0] with stdout and stderr into <log_dir>/<name>.log.
  std::size_t start(const std::string& name, const std::vector<std::string>& argv) {
    procs_.push_back(std::make_unique<Child>(name, argv, log_dir_ / (name + ".log")));
    return procs_.size() - 1;
  }

  Child& operator[](std::size_t i) { return *procs_[i]; }
  /// Exit code of process i, -1 while it runs.
  int exit_code(std::size_t i) { return procs_[i]->exit_code().value_or(-1); }

  /// Reaps whatever has ended; returns true if every process has.
  bool poll() {
    bool all = true;
    for (auto& p : procs_) all = !p->running() && all;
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

  void kill(std::size_t i, int sig) { procs_[i]->signal(sig); }
  void kill_all() {
    for (auto& p : procs_) p->kill_and_reap();
  }

  std::string log(std::size_t i) const { return procs_[i]->log_text(); }

 private:
  std::filesystem::path log_dir_;
  std::vector<std::unique_ptr<Child>> procs_;  // destroyed: SIGKILLed and reaped
};

}  // namespace fahv::e2e
