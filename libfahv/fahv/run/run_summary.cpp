#include "fahv/run/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fahv::run {

using model::kRadToDeg;

SummaryAccumulator::SummaryAccumulator(std::string controller, std::string reference_case,
                                       double control_period_s) {
  s_.controller = std::move(controller);
  s_.reference_case = std::move(reference_case);
  s_.control_period_s = control_period_s;
}

RunSummary SummaryAccumulator::finish(RunMode mode, RunStatus status, std::string reason,
                                      double wall_time_s) const {
  RunSummary s = s_;
  s.mode = mode;
  s.status = status;
  s.reason = std::move(reason);
  s.wall_time_s = wall_time_s;
  s.real_time_factor = s.sim_time_s / wall_time_s;
  s.steps_per_second = static_cast<double>(s.steps) / wall_time_s;
  return s;
}

void SummaryAccumulator::add(const StateSample& x, const ReferenceSample& r) {
  last_e_V_ = x.x(model::kV) - r.r(0);
  last_e_h_ = x.x(model::kH) - r.r(1);
  s_.max_abs_e_V_ft_s = std::max(s_.max_abs_e_V_ft_s, std::abs(last_e_V_));
  s_.max_abs_e_h_ft = std::max(s_.max_abs_e_h_ft, std::abs(last_e_h_));
  s_.final_e_V_ft_s = last_e_V_;
  s_.final_e_h_ft = last_e_h_;
  s_.max_abs_alpha_deg = std::max(s_.max_abs_alpha_deg, std::abs(x.x(model::kAlpha)) * kRadToDeg);
  const double gamma = x.x(model::kTheta) - x.x(model::kAlpha);
  s_.max_abs_gamma_deg = std::max(s_.max_abs_gamma_deg, std::abs(gamma) * kRadToDeg);
  s_.steps = x.step;
  s_.sim_time_s = x.t;
}

void SummaryAccumulator::add(const ControlSample& u) {
  const double Phi = u.u(model::kPhi);
  const double de = u.u(model::kDeltaE) * kRadToDeg;
  if (!have_u_) {
    s_.Phi_min = s_.Phi_max = Phi;
    s_.delta_e_min_deg = s_.delta_e_max_deg = de;
    have_u_ = true;
  }
  s_.Phi_min = std::min(s_.Phi_min, Phi);
  s_.Phi_max = std::max(s_.Phi_max, Phi);
  s_.delta_e_min_deg = std::min(s_.delta_e_min_deg, de);
  s_.delta_e_max_deg = std::max(s_.delta_e_max_deg, de);
  s_.max_abs_s = std::max(s_.max_abs_s, u.s.norm());
  s_.final_rho_hat = u.rho_hat;
}

namespace {
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
}  // namespace

std::string RunSummary::to_json() const {
  std::string j = "{\n";
  auto add = [&](const char* k, const std::string& v, bool last = false) {
    j += std::string("  \"") + k + "\": " + v + (last ? "\n" : ",\n");
  };
  add("controller", json_string(controller));
  add("case", json_string(reference_case));
  add("mode", json_string(std::string(to_string(mode))));
  add("status", json_string(std::string(to_string(status))));
  add("reason", json_string(reason));
  add("steps", std::to_string(steps));
  add("sim_time_s", num(sim_time_s));
  add("control_period_s", num(control_period_s));
  add("max_abs_e_V_ft_s", num(max_abs_e_V_ft_s));
  add("final_e_V_ft_s", num(final_e_V_ft_s));
  add("max_abs_e_h_ft", num(max_abs_e_h_ft));
  add("final_e_h_ft", num(final_e_h_ft));
  add("max_abs_alpha_deg", num(max_abs_alpha_deg));
  add("max_abs_gamma_deg", num(max_abs_gamma_deg));
  add("Phi_min", num(Phi_min));
  add("Phi_max", num(Phi_max));
  add("delta_e_min_deg", num(delta_e_min_deg));
  add("delta_e_max_deg", num(delta_e_max_deg));
  add("max_abs_s", num(max_abs_s));
  add("final_rho_hat", num(final_rho_hat));
  add("wall_time_s", num(wall_time_s));
  add("real_time_factor", num(real_time_factor));
  add("steps_per_second", num(steps_per_second), true);
  return j + "}\n";
}

std::string RunSummary::to_text() const {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "run summary (%s, %s, controller %s)\n"
                "  status                 %s%s%s\n"
                "  steps                  %llu (%.3f s simulated, period %.4g s)\n"
                "  max |V - V_ref|        %.4f ft/s   (final %+.4f ft/s)\n"
                "  max |h - h_ref|        %.4f ft     (final %+.4f ft)\n"
                "  max |alpha|            %.4f deg\n"
                "  max |gamma|            %.4f deg\n"
                "  Phi range              [%.5f, %.5f]\n"
                "  delta_e range          [%.4f, %.4f] deg\n"
                "  max ||s||              %.6g\n"
                "  final rho_hat          %.6g\n"
                "  wall time              %.3f s\n"
                "  real-time factor       %.2f x\n"
                "  lockstep steps/s       %.0f\n",
                reference_case.c_str(), std::string(to_string(mode)).c_str(), controller.c_str(),
                std::string(to_string(status)).c_str(),
                reason.empty() ? "" : ": ", reason.c_str(), static_cast<unsigned long long>(steps),
                sim_time_s, control_period_s, max_abs_e_V_ft_s, final_e_V_ft_s, max_abs_e_h_ft,
                final_e_h_ft, max_abs_alpha_deg, max_abs_gamma_deg, Phi_min, Phi_max,
                delta_e_min_deg, delta_e_max_deg, max_abs_s, final_rho_hat, wall_time_s,
                real_time_factor, steps_per_second);
  return buf;
}

}  // namespace fahv::run
