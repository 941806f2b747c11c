// Wall time of the whole synthesis (trim, linearization, reference model, LMI
// margin bisection, gains), as synthesis_tool runs it minus the file write.
//   bench_synthesis [repetitions=5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "fahv/synthesis/pipeline.hpp"

int main(int argc, char** argv) {
  namespace syn = fahv::synthesis;
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  syn::SynthesisOptions o;
  o.vehicle_file = std::string(FAHV_CONFIG_DIR) + "/vehicle.yaml";
  o.design_file = std::string(FAHV_CONFIG_DIR) + "/design.yaml";
  std::vector<double> wall;
  std::map<std::string, double> stage_sum;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const syn::SynthesisReport r = syn::run_synthesis(o);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    for (const auto& [k, v] : r.timings_s) stage_sum[k] += v;
  }
  std::sort(wall.begin(), wall.end());
  std::printf(
      "bench_synthesis: %d runs, wall time per synthesis: min %.4f s, median %.4f s, max %.4f s "
      "(target < 2 s)\n",
      reps, wall.front(), wall[wall.size() / 2], wall.back());
  std::printf("  mean per stage:");
  for (const auto& [k, v] : stage_sum) std::printf(" %s %.4f s;", k.c_str(), v / reps);
  std::printf("\n");
  return wall[wall.size() / 2] < 2.0 ? 0 : 1;
}
