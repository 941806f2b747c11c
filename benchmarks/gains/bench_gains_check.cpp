// The gains file validated by its mathematics at load (gains_check.hpp): the
// time of read_gains on a real synthesized file (YAML parse, SHA-256, every
// relation) and of check_relations alone, which every reader pays once at
// start-up. Target: well under 1 s.
//   bench_gains_check [Google Benchmark options]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "fahv/gains/gains_check.hpp"
#include "fahv/synthesis/pipeline.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& gains_file() {
  static const fs::path file = [] {
    fahv::synthesis::SynthesisOptions o;
    o.vehicle_file = std::string(FAHV_CONFIG_DIR) + "/vehicle.yaml";
    o.design_file = std::string(FAHV_CONFIG_DIR) + "/design.yaml";
    const fs::path f =
        fs::temp_directory_path() / ("bench_gains_check_" + std::to_string(::getpid()) + ".yaml");
    fahv::synthesis::synthesize_to_file(o, f);
    return f;
  }();
  return file;
}

void BM_ReadGains(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(fahv::gains::read_gains(gains_file()));
}
BENCHMARK(BM_ReadGains)->Unit(benchmark::kMillisecond);

void BM_CheckRelations(benchmark::State& state) {
  const fahv::gains::Gains g = fahv::gains::read_gains(gains_file());
  for (auto _ : state) fahv::gains::check_relations(g, gains_file().string());
  state.counters["relations"] = static_cast<double>(fahv::gains::measure_relations(g).size());
}
BENCHMARK(BM_CheckRelations)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  gains_file();  // the synthesis, outside the timings
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  fs::remove(gains_file(), ec);
  return 0;
}
