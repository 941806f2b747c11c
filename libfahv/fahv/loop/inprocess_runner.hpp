// The whole lockstep loop in one process, with the same library code the nodes
// run and no DDS: the fast path for batch studies, and the reference against
// which distributed runs are checked step by step.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>

#include "fahv/loop/run_config.hpp"
#include "fahv/loop/run_summary.hpp"
#include "fahv/loop/samples.hpp"
#include "fahv/synthesis/gains.hpp"

namespace fahv::loop {

struct InProcessOptions {
  std::optional<std::filesystem::path> trace_file;
  /// Called for every step with the state, the reference and (except at the
  /// last step) the control of that step.
  std::function<void(const StateSample&, const ReferenceSample&, const ControlSample*)> on_step;
  /// Called every progress_interval_s of simulated time.
  std::function<void(const StateSample&, const SummaryAccumulator&)> on_progress;
};

RunSummary run_inprocess(const RunConfig& config, const model::VehicleParams& nominal,
                         const synthesis::Gains& gains, const InProcessOptions& options = {});

}  // namespace fahv::loop
