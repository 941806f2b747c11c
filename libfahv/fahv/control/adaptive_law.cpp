#include "fahv/control/adaptive_law.hpp"

#include <algorithm>
#include <cmath>

namespace fahv::control {

AdaptationSettings load_adaptation(const std::optional<config::Section>& own,
                                   const AdaptationSettings& defaults) {
  AdaptationSettings a = defaults;
  if (!own) return a;
  const auto s = own->optional_section("adaptation");
  if (!s) return a;
  if (s->has("leakage")) {
    const std::string k = s->choice("leakage", {"none", "sigma", "e"});
    a.leakage = k == "none"    ? AdaptationSettings::Leakage::none
                : k == "sigma" ? AdaptationSettings::Leakage::sigma
                               : AdaptationSettings::Leakage::e_modification;
  }
  a.sigma_1_s = s->in_range_or("sigma_1_s", a.sigma_1_s, 0.0, 1e3, "1/s");
  if (a.leakage != AdaptationSettings::Leakage::none && !(a.sigma_1_s > 0.0))
    s->fail("sigma_1_s", std::to_string(a.sigma_1_s),
            "a positive leakage rate (1/s) with leakage "
            "sigma or e");
  // absent: no projection
  if (s->has("rho_hat_max"))
    a.rho_hat_max = s->in_range("rho_hat_max", 1e-12, 1e12, "(bound on rho_hat)");
  s->finish();
  return a;
}

double adapt(double rho_hat, double increment, double e_norm, const AdaptationSettings& a,
             double dt) {
  double leak = 0.0;
  switch (a.leakage) {
    case AdaptationSettings::Leakage::none:
      break;
    case AdaptationSettings::Leakage::sigma:
      leak = a.sigma_1_s * rho_hat;
      break;
    case AdaptationSettings::Leakage::e_modification:
      leak = a.sigma_1_s * e_norm * rho_hat;
      break;
  }
  if (!a.bounded()) return rho_hat + increment;  // Eq. 25 exactly (asmc's default)
  const double next = rho_hat + increment - dt * leak;
  return std::clamp(next, 0.0, a.rho_hat_max);
}

}  // namespace fahv::control
