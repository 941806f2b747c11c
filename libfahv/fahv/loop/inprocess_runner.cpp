#include "fahv/loop/inprocess_runner.hpp"

#include <chrono>
#include <cmath>

#include "fahv/loop/controller_process.hpp"
#include "fahv/loop/plant_process.hpp"
#include "fahv/loop/trace.hpp"

namespace fahv::loop {

RunSummary run_inprocess(const RunConfig& config, const model::VehicleParams& nominal,
                         const synthesis::Gains& gains, const InProcessOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  PlantProcess plant(config, nominal, gains);
  reference::ReferenceGenerator reference(
      reference::ReferenceModel{gains.x_trim, gains.u_trim, gains.Am, gains.Bm}, config.reference,
      nominal, config.loop.control_period_s);
  ControllerProcess controller(config, gains);
  SummaryAccumulator acc(controller.name(), reference::case_name(config.reference.which),
                         config.loop.control_period_s);
  std::optional<TraceWriter> trace;
  if (options.trace_file) trace.emplace(*options.trace_file);

  const auto progress_every = static_cast<std::uint64_t>(
      std::max(1.0, std::round(config.loop.progress_interval_s / config.loop.control_period_s)));
  std::string failure;
  for (;;) {
    const StateSample& x = plant.current();
    const ReferenceSample& r = reference.sample();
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
  RunSummary s = acc.summary();
  s.mode = "in-process";
  if (!failure.empty()) {
    s.status = "failed";
    s.reason = failure;
  } else if (plant.current().status == PlantStatus::kAborted) {
    s.status = "aborted";
    s.reason = plant.abort_reason();
  } else {
    s.status = "finished";
  }
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  s.real_time_factor = s.sim_time_s / s.wall_time_s;
  s.steps_per_second = static_cast<double>(s.steps) / s.wall_time_s;
  return s;
}

}  // namespace fahv::loop
