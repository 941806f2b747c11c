#include "fahv/synthesis/design_config.hpp"

#include <cmath>
#include <string>

namespace fahv::synthesis {
namespace {

// Reads a [min, max] pair with min < max.
void read_bounds(const config::Section& s, const std::string& key, double min, double max,
                 const std::string& unit, double factor, double& lo, double& hi) {
  const auto v = s.numbers(key, 2);
  for (std::size_t i = 0; i < 2; ++i) {
    if (!(v[i] >= min && v[i] <= max))
      s.fail(key + "[" + std::to_string(i) + "]", config::number_text(v[i]),
             "a number in " + config::range_text(min, max, unit));
  }
  if (!(v[0] < v[1]))
    s.fail(key, std::to_string(v[0]) + ", " + std::to_string(v[1]), "[min, max] with min < max");
  lo = v[0] * factor;
  hi = v[1] * factor;
}

// A mapping with one positive number per state (or input) name.
template <std::size_t N, typename Vec>
Vec read_named_positive(const config::Section& parent, const std::string& key,
                        const std::array<std::string_view, N>& names, const std::string& unit) {
  const config::Section s = parent.section(key);
  Vec out;
  for (std::size_t i = 0; i < N; ++i)
    out(static_cast<Eigen::Index>(i)) = s.in_range(std::string(names[i]), 1e-12, 1e12, unit);
  s.finish();
  return out;
}

// lmi.r: a positive number or {fraction_of_margin: f}, f in (0, 1).
void read_r_choice(const config::Section& s, LmiDesign& lmi) {
  if (!s.has("r")) s.fail("r", "missing: expected a positive number or {fraction_of_margin: f}");
  if (s.node()["r"].IsMap()) {
    const config::Section r = s.section("r");
    lmi.r_is_fraction = true;
    lmi.r_fraction = r.positive("fraction_of_margin");
    if (!(lmi.r_fraction < 1.0))
      r.fail("fraction_of_margin", std::to_string(lmi.r_fraction), "a number in (0, 1)");
    r.finish();
  } else {
    lmi.r_is_fraction = false;
    lmi.r_value = s.in_range("r", 1e-12, 1e6, "(robustness bound)");
  }
}

IntegralDesign read_integral_design(const config::Section& s, const LmiDesign& lmi) {
  IntegralDesign d;
  {
    const config::Section sc = s.section("scaling");
    d.scale = Eigen::Vector2d(sc.in_range("V_integral_ft", 1e-6, 1e9, "ft"),
                              sc.in_range("h_integral_ft_s", 1e-6, 1e9, "ft*s"));
    sc.finish();
  }
  {
    const config::Section w = s.section("lqr_weights");
    d.lqr_weight = Eigen::Vector2d(w.in_range("V_integral", 1e-12, 1e12, "(LQR weight)"),
                                   w.in_range("h_integral", 1e-12, 1e12, "(LQR weight)"));
    w.finish();
  }
  {
    const config::Section l = s.section("lmi");
    d.lmi = lmi;
    read_r_choice(l, d.lmi);
    l.finish();
  }
  {
    const config::Section a = s.section("adaptive");
    d.q = a.in_range("q", 0.0, 1e6, "(adaptive gain)");
    d.delta = a.in_range("delta", 1e-9, 1e6, "(boundary layer)");
    a.finish();
  }
  s.finish();
  return d;
}

}  // namespace

DesignConfig load_design_config(const std::filesystem::path& file) {
  DesignConfig d = load_design_config(config::Section::load_file(file));
  d.file = file;
  return d;
}

DesignConfig load_design_config(const config::Section& root) {
  DesignConfig d;
  d.file = root.file();
  const std::string schema = root.string("schema");
  if (schema != kDesignSchema) root.fail("schema", schema, std::string("'") + kDesignSchema + "'");

  {  // trim (method.md §3)
    const config::Section t = root.section("trim");
    d.trim.h_ft = t.in_range("h_ft", 0.0, 3e5, "ft");
    d.trim.V_ft_s = t.in_range("V_ft_s", 100.0, 3e4, "ft/s");
    d.trim.gamma_rad = t.in_range("gamma_deg", -45.0, 45.0, "deg") * model::kDegToRad;
    const config::Section g = t.section("initial_guess");
    d.trim.alpha0_rad = g.in_range("alpha_deg", -45.0, 45.0, "deg") * model::kDegToRad;
    d.trim.Phi0 = g.in_range("Phi", 0.0, 10.0, "(fuel-to-air ratio)");
    d.trim.delta_e0_rad = g.in_range("delta_e_deg", -90.0, 90.0, "deg") * model::kDegToRad;
    g.finish();
    const config::Section b = t.section("bounds");
    read_bounds(b, "alpha_deg", -45.0, 45.0, "deg", model::kDegToRad, d.trim.alpha_min_rad,
                d.trim.alpha_max_rad);
    read_bounds(b, "Phi", 0.0, 10.0, "(fuel-to-air ratio)", 1.0, d.trim.Phi_min, d.trim.Phi_max);
    read_bounds(b, "delta_e_deg", -90.0, 90.0, "deg", model::kDegToRad, d.trim.delta_e_min_rad,
                d.trim.delta_e_max_rad);
    b.finish();
    d.trim.residual_tolerance = t.in_range("residual_tolerance", 1e-15, 1e-2, "1/s");
    t.finish();
  }
  {  // scaling: x_bar = x ./ Dx, u_bar = u ./ Du
    const config::Section s = root.section("scaling");
    d.state_scale = read_named_positive<model::kNumStates, model::State>(
        s, "state", model::kStateNames, "(in the state's unit)");
    d.input_scale = read_named_positive<model::kNumInputs, model::Input>(
        s, "input", model::kInputNames, "(in the input's unit)");
    s.finish();
  }
  {  // LQR weights in scaled coordinates (method.md §4)
    const config::Section s = root.section("lqr");
    d.lqr_state_weight = read_named_positive<model::kNumStates, model::State>(
        s, "state_weights", model::kStateNames, "(weight)");
    d.lqr_input_weight = read_named_positive<model::kNumInputs, model::Input>(
        s, "input_weights", model::kInputNames, "(weight)");
    s.finish();
  }
  {  // Theorem 1 (method.md §5)
    const config::Section s = root.section("lmi");
    read_r_choice(s, d.lmi);
    const config::Section b = s.section("bisection");
    d.lmi.bisection_initial_r = b.in_range("initial_r", 1e-9, 1e9, "(robustness bound)");
    d.lmi.bisection_relative_tolerance = b.positive("relative_tolerance");
    if (!(d.lmi.bisection_relative_tolerance < 0.1))
      b.fail("relative_tolerance", std::to_string(d.lmi.bisection_relative_tolerance),
             "a positive number below 0.1");
    b.finish();
    d.lmi.feasibility_tolerance = s.in_range("feasibility_tolerance", 1e-15, 1e-2, "");
    s.finish();
  }
  {  // adaptive law (Eq. 25, Remark 3)
    const config::Section s = root.section("adaptive");
    d.q = s.in_range("q", 0.0, 1e6, "(adaptive gain)");
    d.delta = s.in_range("delta", 1e-9, 1e6, "(boundary layer)");
    s.finish();
  }
  // asmc_integral (optional): the integral-augmented design.
  if (const auto s = root.optional_section("asmc_integral"))
    d.integral = read_integral_design(*s, d.lmi);
  root.finish();
  return d;
}

}  // namespace fahv::synthesis
