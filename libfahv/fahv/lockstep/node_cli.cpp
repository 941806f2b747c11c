#include "fahv/lockstep/node_cli.hpp"

#include <cstdio>

#include "fahv/config/yaml_reader.hpp"
#include "fahv/transport/signals.hpp"
#include "fahv/transport/topics.hpp"

namespace fahv::lockstep {

void add_node_options(CLI::App& app, NodeArgs& args, const std::string& default_config) {
  args.config_file = default_config;
  app.add_option("--config", args.config_file, "run configuration (YAML)")
      ->check(CLI::ExistingFile);
  app.add_option("--gains", args.gains_file, "gains file from synthesis_tool")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--domain", args.domain_id, "DDS domain id (ROS_DOMAIN_ID)")
      ->check(CLI::Range(0, 232));
  app.add_option("--case", args.reference_case, "case1 | case2 (default: the configuration's)");
  app.add_option("--controller", args.controller, "controller name (default: the configuration's)");
  app.add_option("--horizon", args.horizon_s, "horizon, s (default: the configuration's)");
  app.add_flag("--with-recorder", args.with_recorder,
               "wait for recorder_node to match every topic before step 0");
}

NodeCommon load_node_common(const NodeArgs& args) {
  loop::RunOverrides ov;
  if (!args.reference_case.empty()) ov.reference_case = args.reference_case;
  if (!args.controller.empty()) ov.controller = args.controller;
  if (args.horizon_s > 0.0) ov.horizon_s = args.horizon_s;
  NodeCommon c;
  c.domain_id = args.domain_id;
  c.config = loop::load_run_config(args.config_file, ov);
  c.nominal = model::load_vehicle_params(c.config.vehicle_file);
  c.gains = synthesis::read_gains(args.gains_file);
  if (args.with_recorder) c.extra_subscribers.emplace_back(transport::node::recorder);
  return c;
}

int run_node_main(const std::string& node, const std::function<void()>& body) {
  try {
    transport::install_stop_signals();
    body();
    return kExitOk;
  } catch (const LockstepError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return e.exit_code();
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s: configuration error: %s\n", node.c_str(), e.what());
    return kExitConfig;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", node.c_str(), e.what());
    return kExitConfig;
  }
}

}  // namespace fahv::lockstep
