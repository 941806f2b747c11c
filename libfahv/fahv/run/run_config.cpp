#include "fahv/run/run_config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fahv/control/registry.hpp"

namespace fahv::run {

std::uint64_t LoopSettings::num_steps() const {
  return static_cast<std::uint64_t>(std::llround(horizon_s / control_period_s));
}

std::uint64_t LoopSettings::clock_every() const {
  return static_cast<std::uint64_t>(std::max(1LL, std::llround(clock_period_s / control_period_s)));
}

control::ControllerSettings RunConfig::controller_settings() const {
  control::ControllerSettings s;
  s.control_period_s = loop.control_period_s;
  s.saturation = controller.saturation;
  const auto it = controller.own.find(controller.name);
  if (it != controller.own.end()) s.own = it->second;
  return s;
}

namespace {

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_absolute() ? path : base.parent_path() / path;
}

sim::CvodeSettings load_cvode(const config::Section& s) {
  sim::CvodeSettings c;
  c.rtol = s.positive("rtol");
  const auto atol = s.section("atol");
  for (int i = 0; i < model::kNumStates; ++i) {
    c.atol(i) = atol.positive(std::string(model::kStateNames[static_cast<std::size_t>(i)]));
  }
  atol.finish();
  const auto max_steps = s.integer("max_steps");
  if (max_steps < 1) s.fail("max_steps", std::to_string(max_steps), "a positive integer");
  c.max_steps = static_cast<long>(max_steps);
  c.max_step_s = s.non_negative_or("max_step_s", 0.0);
  s.finish();
  return c;
}

sim::ErkSettings load_erk(const config::Section& s) {
  sim::ErkSettings e;
  const auto n = s.integer("substeps");
  if (n < 1 || n > 1000) s.fail("substeps", std::to_string(n), "an integer in [1, 1000]");
  e.substeps = static_cast<int>(n);
  s.finish();
  return e;
}

}  // namespace

RunConfig load_run_config(const std::filesystem::path& file, const RunOverrides& overrides) {
  const auto root = config::Section::load_file(file);
  RunConfig rc;
  rc.file = file;
  const std::string schema = root.string("schema");
  if (schema != kRunSchema) root.fail("schema", schema, kRunSchema);
  rc.vehicle_file = resolve(file, root.string("vehicle_file"));
  rc.design_file = resolve(file, root.string("design_file"));

  const auto loop = root.section("loop");
  rc.loop.control_period_s = loop.positive("control_period_s");
  rc.loop.horizon_s = loop.positive("horizon_s");
  rc.loop.startup_timeout_s = loop.positive("startup_timeout_s");
  rc.loop.peer_timeout_s = loop.positive("peer_timeout_s");
  rc.loop.progress_interval_s = loop.positive("progress_interval_s");
  rc.loop.clock_period_s = loop.positive("clock_period_s");
  {
    auto text = [](double v) {
      std::ostringstream o;
      o << v;
      return o.str();
    };
    const double ratio = rc.loop.clock_period_s / rc.loop.control_period_s;
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
      loop.fail("clock_period_s", text(rc.loop.clock_period_s),
                "a whole multiple (>= 1) of loop.control_period_s = " +
                    text(rc.loop.control_period_s) + " s");
    }
    // The reference node waits at most peer_timeout_s for the next tick.
    if (rc.loop.clock_period_s > 0.1 * rc.loop.peer_timeout_s) {
      loop.fail("clock_period_s", text(rc.loop.clock_period_s),
                "at most a tenth of loop.peer_timeout_s = " + text(rc.loop.peer_timeout_s) +
                    " s (the reference node stops when no /clock tick comes for that long)");
    }
  }
  loop.finish();
  if (overrides.horizon_s) {
    if (!(*overrides.horizon_s > 0.0) || !std::isfinite(*overrides.horizon_s)) {
      std::ostringstream v;
      v << *overrides.horizon_s;
      throw config::ConfigError("--horizon " + v.str() +
                                ": expected a positive, finite number of seconds");
    }
    rc.loop.horizon_s = *overrides.horizon_s;
  }

  const auto plant = root.section("plant");
  if (plant.has("integrator")) {
    const auto kind = plant.choice("integrator", sim::integrator_names());
    rc.plant.integrator.kind = *sim::parse_integrator(kind);  // choice() checked the name
  }
  rc.plant.integrator.cvode = load_cvode(plant.section("cvode"));
  if (auto erk = plant.optional_section("erk")) rc.plant.integrator.erk = load_erk(*erk);
  rc.plant.alpha_limit_rad = plant.positive("alpha_limit_deg") * model::kDegToRad;
  rc.plant.uncertainty = model::load_uncertainty(plant.section("uncertainty"));
  rc.plant.disturbance = model::load_disturbance(plant.section("disturbance"));
  plant.finish();

  rc.reference = reference::load_reference_settings(root.section("reference"));
  if (overrides.reference_case) {
    const auto which = reference::parse_case(*overrides.reference_case);
    if (!which) {
      throw config::ConfigError("--case '" + *overrides.reference_case +
                                "': expected one of: " + config::join(reference::case_names()));
    }
    rc.reference.which = *which;
  }

  const auto ctrl = root.section("controller");
  rc.controller.name = ctrl.string("name");
  if (overrides.controller) rc.controller.name = *overrides.controller;
  const auto names = control::controller_names();
  if (std::find(names.begin(), names.end(), rc.controller.name) == names.end()) {
    ctrl.fail("name", rc.controller.name, "a registered controller: " + config::join(names));
  }
  rc.controller.saturation = control::load_saturation(ctrl.section("saturation"));
  for (const auto& n : names) {
    if (auto own = ctrl.optional_section(n)) rc.controller.own.emplace(n, *own);
  }
  ctrl.finish();
  root.finish();
  return rc;
}

}  // namespace fahv::run
