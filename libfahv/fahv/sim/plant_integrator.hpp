// CVODE implementation of the plant integrator (integrator.hpp): BDF, dense
// direct solver, the model's exact Jacobian. The solver is re-initialized at
// every period boundary because u jumps there.
#pragma once

#include <memory>
#include <string>

#include "fahv/sim/integrator.hpp"

namespace fahv::sim {

class PlantIntegrator final : public Integrator {
 public:
  PlantIntegrator(const model::VehicleParams& params, const model::Disturbance& disturbance,
                  const CvodeSettings& settings);
  ~PlantIntegrator() override;
  PlantIntegrator(const PlantIntegrator&) = delete;
  PlantIntegrator& operator=(const PlantIntegrator&) = delete;

  /// Sets the state at time t0.
  void reset(double t0, const model::State& x0) override;
  /// Holds u over [time(), t1] and integrates to t1; returns x(t1).
  const model::State& advance(const model::Input& u, double t1) override;

  double time() const override { return t_; }
  const model::State& state() const override { return x_; }
  IntegratorStats stats() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
  model::State x_ = model::State::Zero();
};

}  // namespace fahv::sim
