// bench_recorder_overhead: what recording costs the distributed lockstep loop.
// In one run, flies the three node processes (reference, controller, plant)
// without and with recorder_node, alternating, and reads each run's
// steps_per_second from the plant's --summary-json. Prints every run, the
// medians and their ratio. Target: recording costs <= 10 % of steps/s.
//
//   bench_recorder_overhead [--horizon S] [--rounds N] [--domain D] [--keep DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include "distributed_flight.hpp"

namespace {
namespace fs = std::filesystem;
using fahv::bench::median;
using fahv::bench::node_binary;
using fahv::testing::ChildProcess;
}  // namespace

int main(int argc, char** argv) {
  double horizon = 10.0;
  int rounds = 3;
  int domain = 165;
  std::string keep;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_recorder_overhead: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--horizon")
      horizon = std::stod(next());
    else if (a == "--rounds")
      rounds = std::stoi(next());
    else if (a == "--domain")
      domain = std::stoi(next());
    else if (a == "--keep")
      keep = next();
    else {
      std::fprintf(
          stderr,
          "usage: bench_recorder_overhead [--horizon S] [--rounds N] [--domain D] [--keep DIR]\n");
      return 2;
    }
  }
  try {
    const fs::path dir = keep.empty() ? fs::temp_directory_path() /
                                            ("fahv_bench_recorder_" + std::to_string(::getpid()))
                                      : fs::path(keep);
    fs::create_directories(dir);
    const fs::path gains = dir / "gains.yaml";
    {
      ChildProcess synth("synthesis_tool",
                         {node_binary("synthesis_tool"), "--out", gains.string(), "--quiet"},
                         dir / "synthesis.log");
      const auto code = synth.wait_for(std::chrono::minutes(5));
      if (!code || *code != 0)
        throw std::runtime_error("synthesis_tool failed; log: " + (dir / "synthesis.log").string());
    }
    std::printf("bench_recorder_overhead: horizon %.3g s, %d round(s), DDS domain %d, folder %s\n",
                horizon, rounds, domain, dir.c_str());
    std::vector<double> without, with;
    for (int r = 0; r < rounds; ++r) {
      // Alternate which goes first, so drift in machine load hits both.
      for (int j = 0; j < 2; ++j) {
        const bool record = (r + j) % 2 == 1;
        const double sps = fahv::bench::fly({.dir = dir,
                                             .gains = gains,
                                             .config = {},
                                             .domain = domain,
                                             .horizon_s = horizon,
                                             .record = record},
                                            r);
        (record ? with : without).push_back(sps);
        std::printf("  round %d %-14s %10.1f steps/s\n", r, record ? "with recorder" : "without",
                    sps);
        std::fflush(stdout);
      }
    }
    const double m0 = median(without), m1 = median(with);
    // Each round's pair ran back to back, so its ratio is the least affected by
    // the machine's speed drifting between rounds.
    std::vector<double> paired;
    for (std::size_t r = 0; r < with.size(); ++r) paired.push_back(with[r] / without[r]);
    const double mp = median(paired);
    std::printf("median steps/s without recorder %10.1f\n", m0);
    std::printf("median steps/s with recorder    %10.1f\n", m1);
    std::printf("ratio of the medians             %10.3f  (overhead %.1f %%)\n", m1 / m0,
                100.0 * (1.0 - m1 / m0));
    std::printf("median of the per-round ratios   %10.3f  (overhead %.1f %%, target <= 10 %%)\n",
                mp, 100.0 * (1.0 - mp));
    if (keep.empty()) fs::remove_all(dir);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_recorder_overhead: %s\n", e.what());
    return 1;
  }
}
