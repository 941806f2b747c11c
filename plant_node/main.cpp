// plant_node: the nonlinear FAHV (Eq. 1) integrated with CVODE, the master of
// simulated time. Publishes /fahv/plant/state and /clock, takes /fahv/control,
// and watches the reference feed to report the run summary.
// Exit codes: fahv/app/exit_codes.hpp.
#include <cstdio>

#include "fahv/app/command_line.hpp"
#include "fahv/lockstep/node_cli.hpp"
#include "plant_loop.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fahvsim plant node: the nonlinear vehicle over DDS, in lockstep", "plant_node"};
  fahv::lockstep::NodeArgs args;
  fahv::lockstep::add_node_options(app, args, FAHV_DEFAULT_SIM);
  fahv::run::FlightOutputs outputs;
  fahv::run::add_output_options(app, outputs);
  bool no_progress = false;
  app.add_flag("--no-progress", no_progress, "no progress lines on stderr");
  if (auto code = fahv::app::parse_command_line(app, argc, argv)) return *code;

  return fahv::lockstep::run_node_main("plant_node", [&] {
    fahv::plant_node::PlantNodeOptions opt;
    opt.common = fahv::lockstep::load_node_common(args, fahv::transport::node::plant);
    fahv::run::require_outputs_writable(outputs);
    if (!outputs.trace_file.empty()) opt.trace_file = outputs.trace_file;
    opt.progress = !no_progress;
    opt.on_summary = [&](const fahv::run::RunSummary& s) {
      fahv::run::write_summary_files(s, outputs);
      if (s.status == fahv::run::RunStatus::kAborted) {  // a failure: its error is printed
        std::fprintf(stderr, "plant_node: run %s: %s\n",
                     std::string(fahv::run::to_string(s.status)).c_str(), s.reason.c_str());
      }
    };
    const auto s = fahv::plant_node::run_plant_node(opt);
    return static_cast<int>(fahv::run::exit_code_of(s.status));
  });
}
