#include "fahv/model/disturbance.hpp"

#include <cmath>
#include <vector>

#include "fahv/config/yaml_reader.hpp"

namespace fahv::model {

namespace {

struct UnitChoice {
  const char* name;
  double to_si;
};

std::vector<UnitChoice> units_for(int state) {
  switch (state) {
    case kH:
      return {{"ft/s", 1.0}};
    case kV:
      return {{"ft/s^2", 1.0}};
    case kAlpha:
    case kTheta:
      return {{"rad/s", 1.0}, {"deg/s", kDegToRad}};
    case kQ:
      return {{"rad/s^2", 1.0}, {"deg/s^2", kDegToRad}};
    case kEta1:
    case kEta2:
      return {{"1/s", 1.0}};
    default:
      return {{"1/s^2", 1.0}};
  }
}

}  // namespace

State Disturbance::evaluate(double t) const {
  State f = State::Zero();
  if (!enabled) return f;
  for (int i = 0; i < kNumStates; ++i) {
    const auto& d = terms[static_cast<std::size_t>(i)];
    if (d.amplitude_si == 0.0) continue;
    const double arg = d.omega_rad_s * t + d.phase_rad;
    f(i) = d.amplitude_si *
           (d.waveform == DisturbanceTerm::Waveform::kSin ? std::sin(arg) : std::cos(arg));
  }
  return f;
}

Disturbance load_disturbance(const config::Section& section) {
  Disturbance dist;
  dist.enabled = section.boolean("enabled");
  for (int i = 0; i < kNumStates; ++i) {
    const std::string name(kStateNames[static_cast<std::size_t>(i)]);
    const auto term = section.optional_section(name);
    if (!term) continue;
    auto& d = dist.terms[static_cast<std::size_t>(i)];
    d.waveform = term->choice("waveform", {"sin", "cos"}) == "sin"
                     ? DisturbanceTerm::Waveform::kSin
                     : DisturbanceTerm::Waveform::kCos;
    d.amplitude = term->in_range("amplitude", -1e4, 1e4, "(in its unit)");
    const auto choices = units_for(i);
    std::vector<std::string> names;
    for (const auto& c : choices) names.emplace_back(c.name);
    d.unit = term->choice("unit", names);
    for (const auto& c : choices) {
      if (d.unit == c.name) d.amplitude_si = d.amplitude * c.to_si;
    }
    d.omega_rad_s = term->in_range("omega_rad_s", 0.0, 1e3, "rad/s");
    d.phase_rad = term->in_range_or("phase_rad", 0.0, -7.0, 7.0, "rad");
    term->finish();
  }
  section.finish();
  return dist;
}

}  // namespace fahv::model
