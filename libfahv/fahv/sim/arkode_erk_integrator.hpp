// The same classical RK4 as erk_integrator.hpp, run by SUNDIALS ARKODE's
// ERKStep with the RK4 Butcher table and a fixed step (period / substeps):
// the library implementation of the explicit method, kept to measure against
// the fixed-size Eigen one (README "Integrators": ARKODE's per-stage N_Vector
// operations cost more than the model; the Eigen RK4 is the one shipped as
// the default). An explicit one-step method keeps no history, so the input
// jump at a period boundary needs no reset, unlike CVODE's BDF.
#pragma once

#include <memory>

#include "fahv/sim/integrator.hpp"

namespace fahv::sim {

class ArkodeErkIntegrator final : public Integrator {
 public:
  /// Throws IntegrationError unless settings.substeps >= 1.
  ArkodeErkIntegrator(const model::VehicleParams& params, const model::Disturbance& disturbance,
                      const ErkSettings& settings);
  ~ArkodeErkIntegrator() override;

  void reset(double t0, const model::State& x0) override;
  const model::State& advance(const model::Input& u, double t1) override;

  double time() const override;
  const model::State& state() const override;
  IntegratorStats stats() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fahv::sim
