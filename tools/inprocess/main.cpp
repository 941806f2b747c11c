// fahv_inprocess: the whole closed loop (plant, reference, controller) in one
// process with the same library code as the nodes and no DDS. Fast path for
// batch studies; reference for the distributed-equals-in-process check.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <string>

#include "fahv/loop/inprocess_runner.hpp"
#include "fahv/model/vehicle_params.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Fly one case in-process (no DDS) and print the run summary"};
  std::string config_file = FAHV_DEFAULT_SIM;
  std::string gains_file;
  std::string trace_file, summary_json, summary_txt;
  fahv::loop::RunOverrides ov;
  std::string case_name, controller;
  double horizon = 0.0;
  bool quiet = false;
  app.add_option("--config", config_file, "run configuration (YAML)")->check(CLI::ExistingFile);
  app.add_option("--gains", gains_file, "gains file from synthesis_tool")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--case", case_name, "case1 | case2 (default: from the configuration)");
  app.add_option("--controller", controller, "controller name (default: from the configuration)");
  app.add_option("--horizon", horizon, "horizon, s (default: from the configuration)");
  app.add_option("--trace", trace_file, "write a full-precision per-step trace (CSV)");
  app.add_option("--summary-json", summary_json, "write the summary as JSON");
  app.add_option("--summary-txt", summary_txt, "write the summary as text");
  app.add_flag("--quiet", quiet, "no progress lines");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!case_name.empty()) ov.reference_case = case_name;
    if (!controller.empty()) ov.controller = controller;
    if (horizon > 0.0) ov.horizon_s = horizon;
    const auto config = fahv::loop::load_run_config(config_file, ov);
    const auto nominal = fahv::model::load_vehicle_params(config.vehicle_file);
    const auto gains = fahv::synthesis::read_gains(gains_file);
    fahv::loop::InProcessOptions opt;
    if (!trace_file.empty()) opt.trace_file = trace_file;
    if (!quiet) {
      opt.on_progress = [&](const fahv::loop::StateSample& x,
                            const fahv::loop::SummaryAccumulator& a) {
        std::fprintf(stderr, "  t = %7.1f / %.0f s   e_V = %+9.4f ft/s   e_h = %+9.3f ft\n", x.t,
                     config.loop.horizon_s, a.last_e_V(), a.last_e_h());
      };
    }
    const auto s = fahv::loop::run_inprocess(config, nominal, gains, opt);
    std::fputs(s.to_text().c_str(), stdout);
    if (!summary_json.empty()) std::ofstream(summary_json) << s.to_json();
    if (!summary_txt.empty()) std::ofstream(summary_txt) << s.to_text();
    return s.status == "finished" ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fahv_inprocess: %s\n", e.what());
    return 1;
  }
}
