// recorder_node: records every fahvsim topic (and any topic named with --topic)
// to an MCAP file (ros2 profile), as the serialized CDR bytes received. State,
// reference and control are read from their batch feeds (topic::batch_feeds, 64
// samples per message, so recording costs the loop little) and each sample is
// written on the per-step channel, serialized as its per-step writer does.
//
//   recorder_node [--domain N] --out FILE.mcap [--topic DDS_OR_ROS_NAME[=TYPE]]...
//                 [--compression zstd|lz4|none] [--grace S] [--flush-period S] [--overwrite]
//                 [--bag-metadata] [--last-step N] [--lookahead W]
//
// Sources (fahv/recording/source_check.hpp): a sample is recorded only from
// the writer the flight's node has on that topic: its participant announced
// this flight's id and the topic's publisher name (or, for the rescue of a
// lost peer's batch feed, the rescuer's, and only once the publisher is lost),
// its partitions are the flight's, it matched first; and only when its step
// is within the flight (<= --last-step), increases from that writer and is no
// further ahead of the other feeds than the reference's look-ahead
// (--lookahead) and 4 batches. Anything else is refused and counted: a
// sentence on stderr once per source, and the recording's "fahvsim_sources"
// Metadata record lists every writer seen (GUID, participant, host, pid,
// recorded / repeated / refused samples, why).
//
// Time: MCAP log time = the run's epoch (wall clock at the first stamped
// sample minus its stamp; Metadata record "fahvsim") + simulated time; the
// message stamps stay simulated time. At the end the "rosbag2" Metadata record
// (ROS 2 Jazzy layout) goes into the file, and with --bag-metadata metadata.yaml
// beside it.
//
// Threads: Fast DDS listener threads only push samples to a queue; the main
// thread owns the McapWriter (writes, flushes a chunk every --flush-period of
// wall time, creates the readers of late-discovered topics, decides the end).
//
// End of the run (the file is always finalized: summary, footer). Exit codes
// from fahv/app/exit_codes.hpp:
//   * normal end: the plant's final PlantState (status != 0) was recorded and
//     then every fahvsim writer left, or --grace seconds passed without data:
//     kExitOk;
//   * SIGINT / SIGTERM: kExitOk (stopping the recorder is how a user ends a
//     recording; the file is complete);
//   * a lockstep node (plant, reference, controller) dropped (lease expired:
//     killed or crashed) before the final state, or any of them left and no data
//     came for --grace seconds: kExitPeerLost.
// Errors: a sentence on stderr; the output file cannot be created because of
// the path or --overwrite (exists, no such folder, no permission): kExitUsage;
// any other failure (disk, DDS): kExitInternal.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "fahv/app/command_line.hpp"
#include "fahv/app/output_path.hpp"
#include "fahv/app/signals.hpp"
#include "fahv/app/watchdog.hpp"
#include "fahv/node/network_cli.hpp"
#include "fahv/recording/compression.hpp"
#include "recorder.hpp"

namespace {

// Errors that say the --out path (or the missing --overwrite) is wrong, not
// the machine.
bool is_bad_output_path(const std::error_code& code) {
  if (code.category() != std::generic_category()) return false;
  switch (code.value()) {
    case EEXIST:
    case ENOENT:
    case ENOTDIR:
    case EISDIR:
    case EACCES:
    case EPERM:
    case EROFS:
    case ENAMETOOLONG:
    case ELOOP:
      return true;
    default:
      return false;
  }
}

}  // namespace

int main(int argc, char** argv) {
  namespace rn = fahv::recorder_node;
  namespace app = fahv::app;
  CLI::App cli{
      "recorder_node: records every fahvsim topic (and --topic ones) to MCAP (ros2 profile)",
      "recorder_node"};
  rn::RecorderOptions options;
  std::vector<std::string> topics;
  std::string compression = "zstd";
  app::add_domain_option(cli, options.domain);
  cli.add_option("--out", options.out, "MCAP file to write")->required();
  cli.add_option("--topic", topics,
                 "extra topic to record, DDS (rt/...) or ROS (/...) name, optionally NAME=TYPE; "
                 "without a type "
                 "it is learned from the first discovered writer");
  cli.add_option("--compression", compression, "chunk compression")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  cli.add_option("--grace", options.grace_s,
                 "seconds without data after the final state (or after a peer left) before "
                 "finishing")
      ->check(app::finite_range(0.01, 3600.0, "s"));
  cli.add_option("--flush-period", options.flush_period_s,
                 "write the open chunk at least this often (wall seconds)")
      ->check(app::finite_range(0.001, 3600.0, "s"));
  cli.add_flag("--overwrite", options.mcap.overwrite,
               "replace an existing output file (and metadata.yaml with --bag-metadata)");
  cli.add_flag("--bag-metadata", options.bag_metadata,
               "also write metadata.yaml beside the file, making its folder a rosbag2 (ROS 2 "
               "Jazzy) bag folder for ros2 bag info/play");
  cli.add_option("--last-step", options.last_step,
                 "the flight's last step (loop.horizon_s / loop.control_period_s; fahv_config "
                 "steps): samples with a higher step are refused")
      ->check(CLI::Range(std::uint64_t{1}, rn::RecorderOptions::kMaxFlightSteps));
  cli.add_option("--lookahead", options.lookahead_steps,
                 "the reference node's look-ahead in steps (fahv_config steps): a feed more than "
                 "this (plus 4 batches) ahead of the others is refused")
      ->check(CLI::Range(std::uint64_t{0}, rn::RecorderOptions::kMaxFlightSteps));
  fahv::node::add_flight_network_options(cli, options.participant);
  if (auto code = app::parse_command_line(cli, argc, argv)) return *code;

  return app::run_guarded("recorder_node", [&] {
    fahv::app::install_stop_signals();
    fahv::app::stop_with_parent();  // no orphan recorder when the launcher is killed
    options.mcap.compression = fahv::recording::parse_compression(compression);
    // A folder, a missing folder or an existing file without --overwrite is a
    // usage error naming the option, before any topic is matched.
    fahv::app::require_writable_file("--out", options.out, options.mcap.overwrite);
    // The security files, before the output file is created.
    try {
      fahv::node::check_security_option(options.participant, fahv::transport::node::recorder);
    } catch (const fahv::transport::SecurityError& e) {
      std::fprintf(stderr, "recorder_node: usage error: %s\n", e.what());
      return static_cast<int>(app::kExitUsage);
    }
    std::optional<rn::Recorder> recorder;
    try {
      recorder.emplace(options);
    } catch (const fahv::recording::McapError& e) {
      if (!is_bad_output_path(e.code())) throw;  // run_guarded: kExitInternal
      std::fprintf(stderr, "recorder_node: %s\n", e.what());
      return static_cast<int>(app::kExitUsage);
    }
    for (const auto& t : topics) recorder->add_topic_argument(t);
    // The file is complete when run() returns; deleting the DDS entities after
    // it is bounded (app/watchdog.hpp: never armed, teardown grace 3 s).
    app::Watchdog watchdog("recorder_node", std::chrono::hours(24), std::chrono::seconds(3));
    const int code = recorder->run();
    watchdog.begin_teardown(code);
    recorder.reset();
    return code;
  });
}
