#include "fahv/control/asmc/asmc_controller.hpp"

namespace fahv::control {

void AsmcController::configure(const gains::Gains& gains, const ControllerSettings& settings) {
  gains_ = gains;
  settings_ = settings;
  q_ = gains.q;
  delta_ = gains.delta;
  // controller.asmc may override the synthesized q and delta (for studies).
  if (settings.own) {
    q_ = settings.own->in_range_or("q", q_, 0.0, 1e6, "(adaptive gain)");
    delta_ = settings.own->in_range_or("delta", delta_, 1e-9, 1e6, "(boundary layer)");
  }
  adaptation_ = load_adaptation(settings.own, AdaptationSettings{});  // default: Eq. 25 exactly
  if (settings.own) {
    settings.own->finish();
  }
  reset();
}

ControllerOutput AsmcController::compute(const ControllerInput& in) {
  const ModelFollowing mf = model_following(gains_, in);
  const double e_norm = (mf.e.array() / gains_.state_scale.array()).matrix().norm();
  const double s_norm = mf.s.norm();
  const double S_norm = gains_.S_norm;
  // Hu et al. 2012, Eq. 24: switching term with the boundary layer delta.
  const model::Input u_sw =
      -gains_.SB_inv * (S_norm * e_norm * rho_hat_ / (s_norm + delta_)) * mf.s;
  ControllerOutput out;
  out.u = settings_.saturation.apply(gains_.u_trim + mf.u_lin_dev + u_sw);
  out.s = mf.s;
  out.rho_hat = rho_hat_;
  // Eq. 25: d(rho_hat)/dt = q ||s|| ||S|| ||e|| (bounded if controller.asmc.adaptation says so).
  rho_hat_ = adapt(rho_hat_, settings_.control_period_s * q_ * s_norm * S_norm * e_norm, e_norm,
                   adaptation_, settings_.control_period_s);
  return out;
}

}  // namespace fahv::control
