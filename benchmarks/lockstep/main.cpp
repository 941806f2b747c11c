// bench_lockstep: how fast the lockstep loop runs, against what the middleware
// allows. One lockstep step is a plant -> controller -> plant round trip (the
// reference node runs one step ahead, off the critical path), so the raw
// round trip of the same message sizes is its ceiling.
//
//   bench_lockstep [--horizon S] [--repeat N] [--domain D]
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dds_roundtrip.hpp"
#include "fahv/loop/inprocess_runner.hpp"
#include "fahv/model/vehicle_params.hpp"

extern char** environ;

namespace {

std::string bin(const std::string& rel) { return std::string(FAHV_BINARY_DIR) + "/" + rel; }

pid_t spawn(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ) != 0) {
    throw std::runtime_error("cannot start " + argv[0]);
  }
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

double json_number(const std::filesystem::path& file, const std::string& key) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto pos = text.find("\"" + key + "\": ");
  if (pos == std::string::npos) throw std::runtime_error(file.string() + ": no " + key);
  return std::strtod(text.c_str() + pos + key.size() + 4, nullptr);
}

// One distributed run of the three node programs; returns steps per second.
double distributed_steps_per_second(const std::filesystem::path& dir, const std::string& config,
                                    const std::string& gains, int domain, double horizon) {
  const std::vector<std::string> common = {"--config", config, "--gains", gains, "--domain",
                                           std::to_string(domain), "--horizon",
                                           std::to_string(horizon)};
  auto args = [&](const std::string& exe, std::vector<std::string> extra) {
    std::vector<std::string> a = {bin(exe)};
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const auto summary = dir / "summary.json";
  std::vector<pid_t> pids = {
      spawn(args("reference_node/reference_node", {}), dir / "reference.log"),
      spawn(args("controller_node/controller_node", {}), dir / "controller.log"),
      spawn(args("plant_node/plant_node", {"--no-progress", "--summary-json", summary.string()}),
            dir / "plant.log")};
  bool ok = true;
  for (pid_t p : pids) {
    int status = 0;
    waitpid(p, &status, 0);
    ok = ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  if (!ok) throw std::runtime_error("a node failed; logs in " + dir.string());
  return json_number(summary, "steps_per_second");
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (int rc = fahv::bench::maybe_run_roundtrip_echo(argc, argv); rc >= 0) return rc;
  CLI::App app{"Lockstep steps per second: distributed, in-process, and the raw DDS round trip"};
  double horizon = 10.0;
  int repeat = 3;
  int domain = 91;
  std::string config = FAHV_DEFAULT_SIM;
  app.add_option("--horizon", horizon, "simulated seconds per run (1 ms steps)");
  app.add_option("--repeat", repeat, "runs of each kind, interleaved; the median is reported");
  app.add_option("--domain", domain, "DDS domain id");
  app.add_option("--config", config, "run configuration");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto dir = std::filesystem::temp_directory_path() / ("fahv_bench_lockstep_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const std::string gains = (dir / "gains.yaml").string();
    const std::string synth = bin("synthesis_tool/synthesis_tool") + " --quiet --out " + gains;
    if (std::system(synth.c_str()) != 0) throw std::runtime_error("synthesis failed: " + synth);

    const auto rc = fahv::loop::load_run_config(config, {.reference_case = {}, .controller = {},
                                                         .horizon_s = horizon});
    const auto nominal = fahv::model::load_vehicle_params(rc.vehicle_file);
    const auto g = fahv::synthesis::read_gains(gains);
    const int steps = static_cast<int>(rc.loop.num_steps());

    std::vector<double> raw, dist, inproc;
    for (int i = 0; i < repeat; ++i) {
      fahv::bench::RoundtripOptions ro;
      ro.domain = domain + 1;
      ro.count = steps;
      raw.push_back(fahv::bench::measure_raw_roundtrip(ro).rate_hz);
      dist.push_back(distributed_steps_per_second(dir, config, gains, domain, horizon));
      inproc.push_back(fahv::loop::run_inprocess(rc, nominal, g).steps_per_second);
      std::printf("run %d: raw round trip %8.0f /s   distributed %8.0f steps/s   in-process %8.0f steps/s\n",
                  i + 1, raw.back(), dist.back(), inproc.back());
    }
    const double r = median(raw), d = median(dist), p = median(inproc);
    std::printf("\nmedian of %d (%d steps of %.3g s each, case %s, controller %s)\n", repeat, steps,
                rc.loop.control_period_s, fahv::reference::case_name(rc.reference.which),
                rc.controller.name.c_str());
    std::printf("  raw Fast DDS round trip (PlantState ping, Control pong): %9.0f /s\n", r);
    std::printf("  distributed lockstep loop (3 processes):                %9.0f steps/s\n", d);
    std::printf("  in-process runner (same library code, no DDS):          %9.0f steps/s\n", p);
    std::printf("  distributed / raw round trip:                           %9.1f %%  (target >= 70 %%)\n",
                100.0 * d / r);
    std::filesystem::remove_all(dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_lockstep: %s\n", e.what());
    return 1;
  }
  return 0;
}
