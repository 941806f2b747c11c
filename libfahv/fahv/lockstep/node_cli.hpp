// The command line every lockstep node shares, and the start-up that turns it
// into a NodeCommon (configuration, vehicle and gains read and validated once).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "fahv/lockstep/node_runtimes.hpp"

namespace fahv::lockstep {

struct NodeArgs {
  std::string config_file;
  std::string gains_file;
  int domain_id = 0;
  std::string reference_case;
  std::string controller;
  double horizon_s = 0.0;
  bool with_recorder = false;
};

void add_node_options(CLI::App& app, NodeArgs& args, const std::string& default_config);
/// Loads everything; throws config::ConfigError / std::runtime_error naming the file.
NodeCommon load_node_common(const NodeArgs& args);

/// Runs `body` with the signal handlers installed; prints the error of a
/// failure as "<node>: <message>" and returns the node's exit code.
int run_node_main(const std::string& node, const std::function<void()>& body);

}  // namespace fahv::lockstep
