// plant_node: the nonlinear FAHV (Eq. 1) integrated with CVODE, the master of
// simulated time. Publishes /fahv/plant/state and /clock, takes /fahv/control,
// and watches /fahv/reference to report the run summary.
#include <cstdio>
#include <fstream>

#include "fahv/lockstep/node_cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fahvsim plant node: the nonlinear vehicle over DDS, in lockstep"};
  fahv::lockstep::NodeArgs args;
  fahv::lockstep::add_node_options(app, args, FAHV_DEFAULT_SIM);
  std::string trace, summary_json, summary_txt;
  bool no_progress = false;
  app.add_option("--trace", trace, "write a full-precision per-step trace (CSV)");
  app.add_option("--summary-json", summary_json, "write the run summary as JSON");
  app.add_option("--summary-txt", summary_txt, "write the run summary as text");
  app.add_flag("--no-progress", no_progress, "no progress lines on stderr");
  CLI11_PARSE(app, argc, argv);

  int aborted = 0;
  const int code = fahv::lockstep::run_node_main("plant_node", [&] {
    fahv::lockstep::PlantNodeOptions opt;
    opt.common = fahv::lockstep::load_node_common(args);
    if (!trace.empty()) opt.trace_file = trace;
    opt.progress = !no_progress;
    const auto s = fahv::lockstep::run_plant_node(opt);
    if (!summary_json.empty()) std::ofstream(summary_json) << s.to_json();
    if (!summary_txt.empty()) std::ofstream(summary_txt) << s.to_text();
    if (s.status != "finished") {
      std::fprintf(stderr, "plant_node: run aborted %s\n", s.reason.c_str());
      aborted = fahv::lockstep::kExitAborted;
    }
  });
  return code != 0 ? code : aborted;
}
