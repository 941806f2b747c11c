#include "fahv/model/vehicle_params.hpp"

#include "fahv/config/yaml_reader.hpp"

namespace fahv::model {

VehicleParams load_vehicle_params(const std::filesystem::path& file) {
  return load_vehicle_params(config::Section::load_file(file));
}

VehicleParams load_vehicle_params(const config::Section& root) {
  VehicleParams p;
  const std::string schema = root.string("schema");
  if (schema != "fahvsim.vehicle/1") root.fail("schema", schema, "fahvsim.vehicle/1");

  const auto mass = root.section("mass_properties");
  p.m = mass.positive("m");
  p.Iyy = mass.positive("Iyy");
  mass.finish();

  const auto geo = root.section("geometry");
  p.S = geo.positive("S");
  p.cbar = geo.positive("cbar");
  p.zT = geo.number("zT");
  geo.finish();

  const auto env = root.section("environment");
  p.g = env.non_negative("g");
  p.rho0 = env.positive("rho0");
  p.h0 = env.number("h0");
  p.hs = env.positive("hs");
  env.finish();

  const auto aero = root.section("aerodynamics");
  p.CL_alpha = aero.number("CL_alpha");
  p.CL_delta_e = aero.number("CL_delta_e");
  p.CL_0 = aero.number("CL_0");
  p.CD_alpha2 = aero.number("CD_alpha2");
  p.CD_alpha = aero.number("CD_alpha");
  p.CD_delta_e2 = aero.number("CD_delta_e2");
  p.CD_delta_e = aero.number("CD_delta_e");
  p.CD_0 = aero.number("CD_0");
  p.CM_alpha2 = aero.number("CM_alpha2");
  p.CM_alpha = aero.number("CM_alpha");
  p.CM_0 = aero.number("CM_0");
  p.c_e = aero.number("c_e");
  aero.finish();

  const auto prop = root.section("propulsion");
  for (std::size_t i = 0; i < p.beta.size(); ++i) {
    p.beta[i] = prop.number("beta" + std::to_string(i + 1));
  }
  prop.finish();

  const auto el = root.section("elastic");
  p.zeta1 = el.non_negative("zeta1");
  p.omega1 = el.positive("omega1");
  p.zeta2 = el.non_negative("zeta2");
  p.omega2 = el.positive("omega2");
  p.psi1 = el.number("psi1");
  p.psi2 = el.number("psi2");
  p.N1_alpha2 = el.number("N1_alpha2");
  p.N1_alpha = el.number("N1_alpha");
  p.N1_0 = el.number("N1_0");
  p.N2_alpha2 = el.number("N2_alpha2");
  p.N2_alpha = el.number("N2_alpha");
  p.N2_delta_e = el.number("N2_delta_e");
  p.N2_0 = el.number("N2_0");
  el.finish();

  root.finish();
  return p;
}

}  // namespace fahv::model
