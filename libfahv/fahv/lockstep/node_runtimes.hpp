// The run loop of each lockstep node over DDS (method of the loop: see
// fahv/loop). Step k:
//   plant_node       publishes x_k at t_k (and /clock every clock period), waits
//                    for u_k, holds it over [t_k, t_k+1), integrates, publishes
//                    x_k+1
//   reference_node   the reference is open loop, so it runs ahead: r_0 .. r_W at
//                    start, then up to r_k+W on each /clock tick t_k (W = two
//                    clock periods), each window as ReferenceBatch messages on
//                    its batch feed (reference_window.hpp); it never reads x
//                    and stays off the plant-controller critical path
//   controller_node  on x_k and r_k (same step) publishes u_k for exactly step k
// x_k and u_k travel on the lockstep lane (transport::Lane); the same samples
// go in batches to the recorder and ROS 2 tools (observation_writer.hpp).
// The plant's last sample has status "finished" (or "aborted"); every node then
// ends. Each function returns normally at the end of the run and throws
// LockstepError (with the exit code) otherwise.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fahv/lockstep/peer_guard.hpp"
#include "fahv/loop/run_config.hpp"
#include "fahv/loop/run_summary.hpp"
#include "fahv/model/vehicle_params.hpp"
#include "fahv/synthesis/gains.hpp"

namespace fahv::lockstep {

struct NodeCommon {
  int domain_id = 0;
  loop::RunConfig config;
  model::VehicleParams nominal;
  synthesis::Gains gains;
  /// Extra subscribers every writer must match before step 0 (e.g. recorder_node).
  std::vector<std::string> extra_subscribers;
};

struct PlantNodeOptions {
  NodeCommon common;
  std::optional<std::filesystem::path> trace_file;
  bool progress = true;
};

/// Runs the plant; returns the summary (status finished or aborted).
loop::RunSummary run_plant_node(const PlantNodeOptions& options);
void run_reference_node(const NodeCommon& options);
void run_controller_node(const NodeCommon& options);

}  // namespace fahv::lockstep
