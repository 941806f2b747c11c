// Fixed-step explicit Runge-Kutta implementation of the plant integrator
// (integrator.hpp): the classical fourth-order method (Butcher 1964; Hairer,
// Norsett & Wanner, Solving ODEs I, Table 1.2 "RK4") with n equal sub-steps per
// control period, on fixed-size Eigen vectors. A single-step method needs no
// history, so the input jump at a period boundary costs nothing, unlike the
// CVODE restart. With h = period / n:
//
//   k1 = F(t, x),  k2 = F(t + h/2, x + h/2 k1),  k3 = F(t + h/2, x + h/2 k2),
//   k4 = F(t + h, x + h k3),  x <- x + h/6 (k1 + 2 k2 + 2 k3 + k4),
//   F(t, x) = f_model(x, u) + f_dist(t).
//
// The global error is O(h^4); README "Integrators" gives the measured
// difference against CVODE at rtol 1e-12.
#pragma once

#include "fahv/sim/integrator.hpp"

namespace fahv::sim {

class ErkIntegrator final : public Integrator {
 public:
  /// Throws IntegrationError unless settings.substeps >= 1.
  ErkIntegrator(const model::VehicleParams& params, const model::Disturbance& disturbance,
                const ErkSettings& settings);

  void reset(double t0, const model::State& x0) override;
  const model::State& advance(const model::Input& u, double t1) override;

  double time() const override { return t_; }
  const model::State& state() const override { return x_; }
  IntegratorStats stats() const override { return stats_; }

 private:
  model::VehicleParams params_;
  model::Disturbance disturbance_;
  ErkSettings settings_;
  IntegratorStats stats_;
  double t_ = 0.0;
  model::State x_ = model::State::Zero();
};

}  // namespace fahv::sim
