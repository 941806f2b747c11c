#include "fahv/run/flight_inputs.hpp"

#include "fahv/gains/provenance.hpp"

namespace fahv::run {

void add_flight_options(CLI::App& app, FlightArgs& args, const std::string& default_config) {
  args.config_file = default_config;
  app.add_option("--config", args.config_file, "run configuration (YAML)")
      ->check(CLI::ExistingFile);
  app.add_option("--gains", args.gains_file, "gains file from synthesis_tool")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--case", args.reference_case, "case1 | case2 (default: the configuration's)");
  app.add_option("--controller", args.controller, "controller name (default: the configuration's)");
  app.add_option("--horizon", args.horizon_s, "horizon, s (default: the configuration's)");
}

FlightInputs load_flight_inputs(const FlightArgs& args) {
  RunOverrides ov;
  ov.reference_case = args.reference_case;
  ov.controller = args.controller;
  ov.horizon_s = args.horizon_s;
  FlightInputs f;
  f.config = load_run_config(args.config_file, ov);
  f.nominal = model::load_vehicle_params(f.config.vehicle_file);
  f.gains = gains::read_gains(args.gains_file);
  gains::require_made_for_vehicle(f.gains, args.gains_file, f.config.vehicle_file);
  return f;
}

}  // namespace fahv::run
