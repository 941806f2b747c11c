// One distributed flight of the node programs for benchmarks: the three
// lockstep nodes (and optionally recorder_node) as separate processes, the
// plant's steps_per_second read back from its --summary-json.
#pragma once

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "child_process.hpp"

namespace fahv::bench {

namespace fs = std::filesystem;

inline std::string node_binary(const std::string& node) {
  return std::string(FAHV_BINARY_DIR) + "/" + node + "/" + node;
}

inline double read_steps_per_second(const fs::path& json) {
  std::ifstream in(json);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(R"("steps_per_second"\s*:\s*([0-9.eE+-]+))"))) {
    throw std::runtime_error(json.string() + ": no steps_per_second in the plant's summary.");
  }
  return std::stod(m[1]);
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Flight {
  fs::path dir;  ///< logs, summaries and recordings go here
  fs::path gains;
  fs::path config;  ///< empty: the nodes' default sim.yaml
  int domain = 0;
  double horizon_s = 10.0;
  bool record = false;  ///< also run recorder_node (nodes wait for it)
};

/// Flies once; returns the plant's steps/s. Throws naming the node that failed.
inline double fly(const Flight& f, int index) {
  using fahv::testing::ChildProcess;
  const std::string tag = (f.record ? "rec" : "norec") + std::to_string(index);
  const fs::path json = f.dir / ("summary_" + tag + ".json");
  std::vector<std::string> common{"--gains",   f.gains.string(),
                                  "--domain",  std::to_string(f.domain),
                                  "--horizon", std::to_string(f.horizon_s)};
  if (!f.config.empty()) common.insert(common.end(), {"--config", f.config.string()});
  if (f.record) common.push_back("--with-recorder");
  std::vector<std::unique_ptr<ChildProcess>> procs;
  auto start = [&](const std::string& node, std::vector<std::string> argv) {
    procs.push_back(
        std::make_unique<ChildProcess>(node, std::move(argv), f.dir / (node + "_" + tag + ".log")));
  };
  auto node_argv = [&](const std::string& node, std::vector<std::string> extra) {
    std::vector<std::string> argv{node_binary(node)};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  };
  if (f.record) {
    start("recorder_node", {node_binary("recorder_node"), "--domain", std::to_string(f.domain),
                            "--out", (f.dir / ("run_" + tag + ".mcap")).string()});
  }
  start("reference_node", node_argv("reference_node", {}));
  start("controller_node", node_argv("controller_node", {}));
  start("plant_node", node_argv("plant_node", {"--no-progress", "--summary-json", json.string()}));
  const auto timeout =
      std::chrono::milliseconds(static_cast<long>(f.horizon_s * 1000 * 20 + 60000));
  for (auto& p : procs) {
    const auto code = p->wait_for(timeout);
    if (!code || *code != 0) {
      throw std::runtime_error(
          p->name() + " (" + tag + ") " +
          (code ? "exited with code " + std::to_string(*code) : std::string("did not finish")) +
          "; log: " + (f.dir / (p->name() + "_" + tag + ".log")).string());
    }
  }
  return read_steps_per_second(json);
}

}  // namespace fahv::bench
