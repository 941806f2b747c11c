#include "fahv/model/vehicle_params.hpp"

#include "fahv/config/yaml_reader.hpp"

namespace fahv::model {

namespace {
// An aerodynamic coefficient (-, 1/rad or 1/rad^2): finite and at most 1e3 in
// size, which no airframe approaches and which keeps the forces finite.
double coefficient(const config::Section& s, const std::string& key) {
  return s.in_range(key, -1e3, 1e3, "(per rad^n)");
}
}  // namespace

VehicleParams load_vehicle_params(const std::filesystem::path& file) {
  return load_vehicle_params(config::Section::load_file(file));
}

VehicleParams load_vehicle_params(const config::Section& root) {
  VehicleParams p;
  const std::string schema = root.string("schema");
  if (schema != "fahvsim.vehicle/1") root.fail("schema", schema, "fahvsim.vehicle/1");

  const auto mass = root.section("mass_properties");
  p.m = mass.in_range("m", 1.0, 1e6, "slug/ft");
  p.Iyy = mass.in_range("Iyy", 1.0, 1e10, "slug*ft^2/ft");
  mass.finish();

  const auto geo = root.section("geometry");
  p.S = geo.in_range("S", 0.01, 1e4, "ft^2/ft");
  p.cbar = geo.in_range("cbar", 0.01, 1e4, "ft");
  p.zT = geo.in_range("zT", -1e3, 1e3, "ft");
  geo.finish();

  const auto env = root.section("environment");
  p.g = env.in_range("g", 0.0, 1e3, "ft/s^2");
  p.rho0 = env.in_range("rho0", 1e-12, 1.0, "slug/ft^3");
  p.h0 = env.in_range("h0", -1e4, 1e6, "ft");
  p.hs = env.in_range("hs", 100.0, 1e6, "ft");
  env.finish();

  const auto aero = root.section("aerodynamics");
  p.CL_alpha = coefficient(aero, "CL_alpha");
  p.CL_delta_e = coefficient(aero, "CL_delta_e");
  p.CL_0 = coefficient(aero, "CL_0");
  p.CD_alpha2 = coefficient(aero, "CD_alpha2");
  p.CD_alpha = coefficient(aero, "CD_alpha");
  p.CD_delta_e2 = coefficient(aero, "CD_delta_e2");
  p.CD_delta_e = coefficient(aero, "CD_delta_e");
  p.CD_0 = coefficient(aero, "CD_0");
  p.CM_alpha2 = coefficient(aero, "CM_alpha2");
  p.CM_alpha = coefficient(aero, "CM_alpha");
  p.CM_0 = coefficient(aero, "CM_0");
  p.c_e = coefficient(aero, "c_e");
  aero.finish();

  const auto prop = root.section("propulsion");
  for (std::size_t i = 0; i < p.beta.size(); ++i) {
    p.beta[i] = prop.in_range("beta" + std::to_string(i + 1), -1e9, 1e9, "lbf/ft/rad^n");
  }
  prop.finish();

  const auto el = root.section("elastic");
  p.zeta1 = el.in_range("zeta1", 0.0, 10.0, "(damping ratio)");
  p.omega1 = el.in_range("omega1", 0.01, 1e4, "rad/s");
  p.zeta2 = el.in_range("zeta2", 0.0, 10.0, "(damping ratio)");
  p.omega2 = el.in_range("omega2", 0.01, 1e4, "rad/s");
  p.psi1 = el.in_range("psi1", -1e8, 1e8, "");
  p.psi2 = el.in_range("psi2", -1e8, 1e8, "");
  p.N1_alpha2 = el.in_range("N1_alpha2", -1e8, 1e8, "");
  p.N1_alpha = el.in_range("N1_alpha", -1e8, 1e8, "");
  p.N1_0 = el.in_range("N1_0", -1e8, 1e8, "");
  p.N2_alpha2 = el.in_range("N2_alpha2", -1e8, 1e8, "");
  p.N2_alpha = el.in_range("N2_alpha", -1e8, 1e8, "");
  p.N2_delta_e = el.in_range("N2_delta_e", -1e8, 1e8, "");
  p.N2_0 = el.in_range("N2_0", -1e8, 1e8, "");
  el.finish();

  root.finish();
  return p;
}

}  // namespace fahv::model
