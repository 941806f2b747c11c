// plant_node: the nonlinear FAHV (Eq. 1) integrated with CVODE, the master of
// simulated time. Publishes /fahv/plant/state and /clock, takes /fahv/control,
// and watches the reference feed to report the run summary.
// Exit codes: fahv/app/exit_codes.hpp.
#include <cstdio>
#include <fstream>

#include "fahv/app/command_line.hpp"
#include "fahv/lockstep/node_cli.hpp"
#include "plant_loop.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fahvsim plant node: the nonlinear vehicle over DDS, in lockstep", "plant_node"};
  fahv::lockstep::NodeArgs args;
  fahv::lockstep::add_node_options(app, args, FAHV_DEFAULT_SIM);
  std::string trace, summary_json, summary_txt;
  bool no_progress = false;
  app.add_option("--trace", trace, "write a full-precision per-step trace (CSV)");
  app.add_option("--summary-json", summary_json, "write the run summary as JSON");
  app.add_option("--summary-txt", summary_txt, "write the run summary as text");
  app.add_flag("--no-progress", no_progress, "no progress lines on stderr");
  if (auto code = fahv::app::parse_command_line(app, argc, argv)) return *code;

  return fahv::lockstep::run_node_main("plant_node", [&] {
    fahv::plant_node::PlantNodeOptions opt;
    opt.common = fahv::lockstep::load_node_common(args);
    if (!trace.empty()) opt.trace_file = trace;
    opt.progress = !no_progress;
    const auto s = fahv::plant_node::run_plant_node(opt);
    if (!summary_json.empty()) std::ofstream(summary_json) << s.to_json();
    if (!summary_txt.empty()) std::ofstream(summary_txt) << s.to_text();
    if (s.status != fahv::run::RunStatus::kFinished) {
      std::fprintf(stderr, "plant_node: run %s: %s\n",
                   std::string(fahv::run::to_string(s.status)).c_str(), s.reason.c_str());
    }
    return static_cast<int>(fahv::run::exit_code_of(s.status));
  });
}
