#include "fahv/control/baseline/baseline_controller.hpp"

namespace fahv::control {

void BaselineController::configure(const gains::Gains& gains, const ControllerSettings& settings) {
  gains_ = gains;
  settings_ = settings;
  if (settings.own) settings.own->finish();  // no settings of its own
}

ControllerOutput BaselineController::compute(const ControllerInput& in) {
  const ModelFollowing mf = model_following(gains_, in);
  ControllerOutput out;
  out.u = settings_.saturation.apply(gains_.u_trim + mf.u_lin_dev);
  out.s = mf.s;
  out.rho_hat = 0.0;
  return out;
}

}  // namespace fahv::control
