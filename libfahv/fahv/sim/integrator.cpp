#include "fahv/sim/integrator.hpp"

#include "fahv/sim/arkode_erk_integrator.hpp"
#include "fahv/sim/erk_integrator.hpp"
#include "fahv/sim/plant_integrator.hpp"

namespace fahv::sim {

std::string_view to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::kCvode:
      return "cvode";
    case IntegratorKind::kErk:
      return "erk";
    case IntegratorKind::kArkodeErk:
      return "arkode";
  }
  return "?";
}

std::optional<IntegratorKind> parse_integrator(std::string_view name) {
  for (const auto kind :
       {IntegratorKind::kCvode, IntegratorKind::kErk, IntegratorKind::kArkodeErk}) {
    if (name == to_string(kind)) return kind;
  }
  return std::nullopt;
}

std::vector<std::string> integrator_names() {
  return {"cvode", "erk", "arkode"};
}

std::unique_ptr<Integrator> make_integrator(const model::VehicleParams& params,
                                            const model::Disturbance& disturbance,
                                            const IntegratorSettings& settings) {
  switch (settings.kind) {
    case IntegratorKind::kCvode:
      return std::make_unique<PlantIntegrator>(params, disturbance, settings.cvode);
    case IntegratorKind::kErk:
      return std::make_unique<ErkIntegrator>(params, disturbance, settings.erk);
    case IntegratorKind::kArkodeErk:
      return std::make_unique<ArkodeErkIntegrator>(params, disturbance, settings.erk);
  }
  throw IntegrationError("make_integrator: unknown integrator kind");
}

}  // namespace fahv::sim
