#pragma once
// Raw DDS round-trip measurement: this process publishes a PlantState-sized
// ping, an echo process (a copy of an executable started with
// `--dds-roundtrip-echo <domain>`) answers with a Control-sized pong, over
// fahv::transport with the lockstep QoS (reliable, KEEP_ALL, synchronous,
// data-sharing off). Topics rt/fahv_bench/ping and rt/fahv_bench/pong.
//
// A program that calls measure_raw_roundtrip with the default echo executable
// (itself) must start main() with:
//   if (int rc = fahv::bench::maybe_run_roundtrip_echo(argc, argv); rc >= 0) return rc;
#include <string>
#include <vector>

namespace fahv::bench {

struct RoundtripOptions {
  int domain = 90;
  int count = 20000;            // measured round trips
  int warmup = 500;             // round trips before measuring
  std::string echo_executable;  // empty: this program (/proc/self/exe)
  double match_timeout_s = 20.0;
};

struct RoundtripResult {
  int count = 0;
  double seconds = 0;  // wall time of the measured round trips
  double rate_hz = 0;  // round trips per second
  double median_us = 0;
  double p99_us = 0;
  double max_us = 0;
};

// Starts the echo process, measures, stops it. Throws std::runtime_error with
// a full sentence on failure (echo not starting, no match, lost reply).
RoundtripResult measure_raw_roundtrip(const RoundtripOptions& options);
// Round trips per second, with default options otherwise.
double measure_raw_roundtrip_rate(int domain, int count);

// The echo side. Returns the exit code.
int run_roundtrip_echo(int domain);
// Returns -1 unless argv is `<prog> --dds-roundtrip-echo <domain>`; then runs
// the echo side and returns its exit code.
int maybe_run_roundtrip_echo(int argc, char** argv);

}  // namespace fahv::bench
