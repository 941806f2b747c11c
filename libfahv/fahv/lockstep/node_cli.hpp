// The command line every lockstep node shares, and the start-up that turns it
// into a NodeCommon (configuration, vehicle and gains read and checked once).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "fahv/lockstep/node_common.hpp"

namespace fahv::lockstep {

struct NodeArgs {
  run::FlightArgs flight;
  int domain_id = 0;
  bool with_recorder = false;
  std::vector<std::string> wait_for;  // observer participant names (--wait-for)
};

/// The flight options (run/flight_inputs.hpp), --domain, --with-recorder and --wait-for.
void add_node_options(CLI::App& app, NodeArgs& args, const std::string& default_config);
/// Loads everything; throws config::ConfigError naming the file and key.
NodeCommon load_node_common(const NodeArgs& args);

/// Runs `body` with the signal handlers installed; prints the error of a
/// failure as "<node>: <message>" and returns the exit code (app/exit_codes.hpp):
/// body's own on success, LockstepError's, kExitUsage for a configuration
/// error, kExitInternal for anything else.
int run_node_main(const std::string& node, const std::function<int()>& body);

}  // namespace fahv::lockstep
