#include "fahv/sim/integrator.hpp"

#include "fahv/sim/erk_integrator.hpp"
#include "fahv/sim/plant_integrator.hpp"

namespace fahv::sim {

std::string_view to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::kCvode:
      return "cvode";
    case IntegratorKind::kErk:
      return "erk";
  }
  return "?";
}

std::vector<std::string> integrator_names() {
  return {"cvode", "erk"};
}

std::unique_ptr<Integrator> make_integrator(const model::VehicleParams& params,
                                            const model::Disturbance& disturbance,
                                            const IntegratorSettings& settings) {
  switch (settings.kind) {
    case IntegratorKind::kCvode:
      return std::make_unique<PlantIntegrator>(params, disturbance, settings.cvode);
    case IntegratorKind::kErk:
      return std::make_unique<ErkIntegrator>(params, disturbance, settings.erk);
  }
  throw IntegrationError("make_integrator: unknown integrator kind");
}

}  // namespace fahv::sim
