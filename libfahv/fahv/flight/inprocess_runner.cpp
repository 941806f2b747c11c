#include "fahv/flight/inprocess_runner.hpp"

#include <chrono>
#include <cmath>

#include "fahv/flight/controller_process.hpp"
#include "fahv/flight/plant_process.hpp"
#include "fahv/flight/reference_process.hpp"
#include "fahv/flight/trace.hpp"

namespace fahv::flight {

RunSummary run_inprocess(const RunConfig& config, const model::VehicleParams& nominal,
                         const gains::Gains& gains, const InProcessOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  PlantProcess plant(config, nominal, gains);
  ReferenceProcess reference(config, nominal, gains);
  ControllerProcess controller(config, gains);
  SummaryAccumulator acc(controller.name(), reference::case_name(config.reference.which),
                         config.loop.control_period_s);
  acc.enable_metrics(make_flight_metrics(config, nominal, gains));
  acc.set_validity(options.validity);
  std::optional<TraceWriter> trace;
  if (options.trace_file) trace.emplace(*options.trace_file);

  const auto progress_every = static_cast<std::uint64_t>(
      std::max(1.0, std::round(config.loop.progress_interval_s / config.loop.control_period_s)));
  std::string failure;
  for (;;) {
    const StateSample& x = plant.current();
    const ReferenceSample& r = reference.current();
    acc.add(x, r);
    if (plant.done()) {
      if (trace) trace->write(x, r, nullptr);
      if (options.on_step) options.on_step(x, r, nullptr);
      break;
    }
    ControlSample u;
    try {
      u = controller.compute(x, r);
    } catch (const std::exception& e) {
      failure = std::string("controller failed: ") + e.what();
      break;
    }
    acc.add(u);
    if (trace) trace->write(x, r, &u);
    if (options.on_step) options.on_step(x, r, &u);
    if (options.on_progress && x.step % progress_every == 0 && x.step > 0) {
      options.on_progress(x, acc);
    }
    plant.advance(u);
    reference.advance();
  }
  if (trace) trace->close();  // the last rows' write can fail too (a full disk)
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!failure.empty()) return acc.finish(RunMode::kInProcess, RunStatus::kFailed, failure, wall);
  return acc.finish(RunMode::kInProcess, plant.end_status(), plant.abort_reason(), wall);
}

}  // namespace fahv::flight
