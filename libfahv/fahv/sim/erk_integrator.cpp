#include "fahv/sim/erk_integrator.hpp"

#include <cstdio>

namespace fahv::sim {

using model::State;

ErkIntegrator::ErkIntegrator(const model::VehicleParams& params,
                             const model::Disturbance& disturbance, const ErkSettings& settings)
    : params_(params), disturbance_(disturbance), settings_(settings) {
  if (settings.substeps < 1) {
    throw IntegrationError("ErkIntegrator: substeps = " + std::to_string(settings.substeps) +
                           ": expected at least 1 RK4 step per control period");
  }
}

void ErkIntegrator::reset(double t0, const State& x0) {
  t_ = t0;
  x_ = x0;
}

const State& ErkIntegrator::advance(const model::Input& u, double t1) {
  if (!(t1 > t_)) {
    throw IntegrationError("ErkIntegrator::advance: t1 = " + std::to_string(t1) +
                           " is not after the current time " + std::to_string(t_));
  }
  model::check_domain(x_, u);  // ModelDomainError, as the CVODE integrator
  const int n = settings_.substeps;
  const double t0 = t_;
  const double h = (t1 - t0) / n;
  const bool disturbed = disturbance_.enabled;
  // The stages are not domain-checked one by one: a stage outside the domain
  // (V <= 0, non-finite) makes the result non-finite or V <= 0, checked below.
  auto F = [&](double t, const State& x) -> State {
    State xd = model::state_derivative_t<double>(params_, x, u);  // Eq. 1
    if (disturbed) xd += disturbance_.evaluate(t);                // Eq. 3
    return xd;
  };
  State x = x_;
  try {
    for (int i = 0; i < n; ++i) {
      // Sub-step times from the period start, so that rounding does not accumulate.
      const double ta = t0 + i * h;
      const double tm = ta + 0.5 * h;
      const double tb = (i + 1 == n) ? t1 : t0 + (i + 1) * h;
      const State k1 = F(ta, x);
      const State k2 = F(tm, x + (0.5 * h) * k1);
      const State k3 = F(tm, x + (0.5 * h) * k2);
      const State k4 = F(tb, x + h * k3);
      x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      stats_.steps += 1;
      stats_.rhs_evals += 4;
    }
    model::check_domain(x, u);
  } catch (const model::ModelDomainError& e) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "integration from t = %.6f s to %.6f s failed: ", t0, t1);
    throw IntegrationError(buf + std::string(e.what()));
  }
  x_ = x;
  t_ = t1;
  return x_;
}

}  // namespace fahv::sim
