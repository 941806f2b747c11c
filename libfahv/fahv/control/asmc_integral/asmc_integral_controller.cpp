#include "fahv/control/asmc_integral/asmc_integral_controller.hpp"

namespace fahv::control {

AdaptationSettings AsmcIntegralController::default_adaptation() {
  AdaptationSettings a;
  a.leakage = AdaptationSettings::Leakage::sigma;
  a.sigma_1_s = 0.01;
  a.rho_hat_max = 3.0;
  return a;
}

void AsmcIntegralController::configure(const gains::Gains& gains,
                                       const ControllerSettings& settings) {
  if (!gains.integral) {
    throw config::ConfigError(
        "asmc_integral: the gains file has no asmc_integral section; add the asmc_integral "
        "section to the design file and run synthesis_tool again");
  }
  gains_ = gains;
  ig_ = *gains.integral;
  settings_ = settings;
  q_ = ig_.q;
  delta_ = ig_.delta;
  lambda_ = kDefaultReachingGain;
  integral_of_ = IntegralOf::x_minus_r;  // measured: half the max |h - h_ref| (study §7)
  anti_windup_ = true;
  if (settings.own) {
    q_ = settings.own->in_range_or("q", q_, 0.0, 1e6, "(adaptive gain)");
    delta_ = settings.own->in_range_or("delta", delta_, 1e-9, 1e6, "(boundary layer)");
    lambda_ = settings.own->in_range_or("reaching_gain_1_s", lambda_, 0.0, 1e3,
                                        "1/s (linear reaching term -lambda s)");
    if (settings.own->has("integral_of")) {
      integral_of_ =
          settings.own->choice("integral_of", {"x_minus_r", "x_minus_xm"}) == "x_minus_xm"
              ? IntegralOf::x_minus_xm
              : IntegralOf::x_minus_r;
    }
    anti_windup_ = settings.own->boolean_or("anti_windup", anti_windup_);
  }
  // One period of the reaching term alone scales s by 1 - lambda dt: past 1 it
  // overshoots, past 2 it diverges. Refused, also when lambda is the default.
  const double dt = settings.control_period_s;
  if (lambda_ * dt > 1.0) {
    const std::string why =
        "lambda * loop.control_period_s = " + config::number_text(lambda_) + " 1/s * " +
        config::number_text(dt) +
        " s: expected at most 1, i.e. reaching_gain_1_s <= " + config::number_text(1.0 / dt) +
        " 1/s at this control period";
    if (settings.own) settings.own->fail("reaching_gain_1_s", why);
    throw config::ConfigError(
        "asmc_integral: key 'controller.asmc_integral.reaching_gain_1_s' "
        "(default " +
        config::number_text(lambda_) + "): " + why);
  }
  adaptation_ = load_adaptation(settings.own, default_adaptation());
  if (settings.own) settings.own->finish();
  reset();
}

ControllerOutput AsmcIntegralController::compute(const ControllerInput& in) {
  const gains::Gains& g = gains_;
  const model::State x_dev = in.x - g.x_trim;
  const Vector2 y_trim(g.x_trim(model::kV), g.x_trim(model::kH));
  const Vector2 r_dev = in.r - y_trim;
  const model::State e = in.x - in.xm;
  gains::AugVector e_a;
  e_a << e, zeta_;
  const Vector2 s = ig_.S * e_a;
  const double e_norm = (e.array() / g.state_scale.array()).matrix().norm();
  const double s_norm = s.norm();
  // Model following (Eq. 24's linear part) on the augmented error model.
  const model::Input u_lin = -g.M * x_dev + g.G * r_dev - ig_.K * e_a - ig_.SB_inv_S_Am * e_a;
  const model::Input u_sw = -ig_.SB_inv * (ig_.S_norm * e_norm * rho_hat_ / (s_norm + delta_)) * s;
  // Linear reaching term: s_dot = ... - lambda s, whatever rho_hat and ||e|| are.
  const model::Input u_reach = -lambda_ * (ig_.SB_inv * s);
  const model::Input u_unsat = g.u_trim + u_lin + u_reach + u_sw;
  ControllerOutput out;
  out.u = settings_.saturation.apply(u_unsat);
  out.s = s;
  out.rho_hat = rho_hat_;
  const bool clipped = settings_.saturation.enabled && out.u != u_unsat;
  if (anti_windup_ && clipped) return out;  // conditional integration
  const double dt = settings_.control_period_s;
  const Vector2 zeta_dot =
      integral_of_ == IntegralOf::x_minus_xm ? Vector2(g.C * e) : Vector2(g.C * in.x - in.r);
  zeta_ += dt * zeta_dot;
  rho_hat_ = adapt(rho_hat_, dt * q_ * s_norm * ig_.S_norm * e_norm, e_norm, adaptation_, dt);
  return out;
}

}  // namespace fahv::control
