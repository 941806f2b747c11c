// bench_dds_roundtrip [--count N] [--domain D] [--warmup N]
// Reliable DDS ping-pong between this process and a copy of itself (the echo),
// PlantState ping, Control pong, lockstep QoS. Prints round trips per second,
// median and p99 round-trip latency.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "dds_roundtrip.hpp"
#include "fahv_msgs/msg/Control.h"
#include "fahv_msgs/msg/PlantState.h"

int main(int argc, char** argv) {
  if (int rc = fahv::bench::maybe_run_roundtrip_echo(argc, argv); rc >= 0) return rc;

  fahv::bench::RoundtripOptions options;
  CLI::App app{
      "Reliable DDS ping-pong between two processes (PlantState ping, Control pong, lockstep "
      "QoS)."};
  app.add_option("--count", options.count, "measured round trips")->check(CLI::PositiveNumber);
  app.add_option("--domain", options.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--warmup", options.warmup, "round trips before measuring")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  try {
    const auto r = fahv::bench::measure_raw_roundtrip(options);
    std::printf("bench_dds_roundtrip: %d round trips in %.3f s on DDS domain %d\n", r.count,
                r.seconds, options.domain);
    std::printf("  ping PlantState (%zu B CDR), pong Control (%zu B CDR), lockstep QoS\n",
                fahv_msgs::msg::PlantState::getCdrSerializedSize(fahv_msgs::msg::PlantState()) + 4,
                fahv_msgs::msg::Control::getCdrSerializedSize(fahv_msgs::msg::Control()) + 4);
    std::printf("  rate %.0f round trips/s, median %.1f us, p99 %.1f us, max %.1f us\n", r.rate_hz,
                r.median_us, r.p99_us, r.max_us);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
