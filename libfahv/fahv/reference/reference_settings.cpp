#include "fahv/reference/reference_settings.hpp"

namespace fahv::reference {

const char* case_name(Case c) {
  return c == Case::kCase1 ? "case1" : "case2";
}

std::vector<std::string> case_names() {
  return {"case1", "case2"};
}

std::optional<Case> parse_case(std::string_view name) {
  if (name == "case1") return Case::kCase1;
  if (name == "case2") return Case::kCase2;
  return std::nullopt;
}

ReferenceSettings load_reference_settings(const config::Section& section) {
  ReferenceSettings s;
  s.which = *parse_case(section.choice("case", case_names()));
  const auto pf = section.section("prefilter");
  s.prefilter_zeta = pf.in_range("zeta", 0.01, 100.0, "(damping ratio)");
  s.prefilter_omega_n_rad_s = pf.in_range("omega_n_rad_s", 1e-4, 10.0, "rad/s");
  pf.finish();
  const auto c1 = section.section("case1");
  s.case1_climb_ft = c1.in_range("climb_ft", -5e4, 5e4, "ft");
  s.case1_qbar_psf = c1.in_range("qbar_psf", 10.0, 1e5, "lbf/ft^2");
  c1.finish();
  const auto c2 = section.section("case2");
  s.case2_step_V_ft_s = c2.in_range("step_V_ft_s", -5e3, 5e3, "ft/s");
  s.case2_step_h_ft = c2.in_range("step_h_ft", -5e4, 5e4, "ft");
  c2.finish();
  const auto sub = section.integer_in_or("substeps", 0, 0, 1000);
  s.substeps = static_cast<int>(sub);
  section.finish();
  return s;
}

}  // namespace fahv::reference
