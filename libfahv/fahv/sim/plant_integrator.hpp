// Integrates the FAHV plant (Eq. 1) plus the additive disturbance f(x, t) (Eq. 3)
// over one control period with the input held constant, using SUNDIALS CVODE
// (BDF, dense direct solver, the model's exact Jacobian). The solver is
// re-initialized at every period boundary because u jumps there.
//
//   x_dot = f_model(x, u; params_true) + f_dist(t)
//
// params_true may differ from the nominal parameters (uncertainty multipliers):
// only the plant sees them.
#pragma once

#include <memory>
#include <string>

#include "fahv/model/disturbance.hpp"
#include "fahv/model/vehicle_model.hpp"

namespace fahv::sim {

struct CvodeSettings {
  double rtol = 1e-8;  ///< relative tolerance
  /// Absolute tolerance per state, in the state's unit (ft, ft/s, rad, ...).
  model::State atol =
      (model::State() << 1e-7, 1e-9, 1e-12, 1e-12, 1e-12, 1e-10, 1e-9, 1e-10, 1e-9).finished();
  long max_steps = 20000;   ///< per control period
  double max_step_s = 0.0;  ///< 0: unlimited
};

/// Raised when the integration fails or leaves the model's domain; what() says why.
class IntegrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IntegratorStats {
  long steps = 0;      ///< internal CVODE steps, cumulative
  long rhs_evals = 0;  ///< right-hand side evaluations, cumulative
  long jac_evals = 0;  ///< Jacobian evaluations, cumulative
};

class PlantIntegrator {
 public:
  PlantIntegrator(const model::VehicleParams& params, const model::Disturbance& disturbance,
                  const CvodeSettings& settings);
  ~PlantIntegrator();
  PlantIntegrator(const PlantIntegrator&) = delete;
  PlantIntegrator& operator=(const PlantIntegrator&) = delete;

  /// Sets the state at time t0.
  void reset(double t0, const model::State& x0);
  /// Holds u over [time(), t1] and integrates to t1; returns x(t1).
  const model::State& advance(const model::Input& u, double t1);

  double time() const { return t_; }
  const model::State& state() const { return x_; }
  IntegratorStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
  model::State x_ = model::State::Zero();
};

}  // namespace fahv::sim
