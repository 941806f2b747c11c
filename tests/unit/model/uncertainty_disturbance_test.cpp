#include <gtest/gtest.h>

#include <cmath>

#include "fahv/config/yaml_reader.hpp"
#include "fahv/model/disturbance.hpp"
#include "fahv/model/uncertainty.hpp"
#include "fahv/model/vehicle_model.hpp"

namespace fahv::model {
namespace {

VehicleParams nominal() {
  return load_vehicle_params(FAHV_CONFIG_DIR "/vehicle.yaml");
}

TEST(Uncertainty, MultipliersScaleExactlyTheListedCoefficients) {
  const auto s = config::Section::from_string("CL_alpha: 1.1\nS: 0.95\nc_e: 0.9\n", "unc.yaml");
  const Uncertainty u = load_uncertainty(s);
  const VehicleParams p0 = nominal();
  const VehicleParams p = apply_uncertainty(p0, u);
  EXPECT_DOUBLE_EQ(p.CL_alpha, 1.1 * p0.CL_alpha);
  EXPECT_DOUBLE_EQ(p.S, 0.95 * p0.S);
  EXPECT_DOUBLE_EQ(p.c_e, 0.9 * p0.c_e);
  EXPECT_EQ(p.CD_0, p0.CD_0);
  EXPECT_EQ(p.m, p0.m);
  EXPECT_FALSE(u.nominal());
  EXPECT_TRUE(Uncertainty{}.nominal());
}

TEST(Uncertainty, UnknownCoefficientAndBadValueAreNamed) {
  try {
    load_uncertainty(config::Section::from_string("CL_beta: 1.1\n", "unc.yaml"));
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unc.yaml: unknown key 'CL_beta'"), std::string::npos)
        << e.what();
  }
  try {
    load_uncertainty(config::Section::from_string("CD_0: -1\n", "unc.yaml"));
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'CD_0' = '-1'"), std::string::npos) << e.what();
  }
}

TEST(Disturbance, MethodSection7DisturbanceInDegreesConvertsToRadians) {
  const auto s = config::Section::from_string(R"(
enabled: true
h:     {waveform: sin, amplitude: 2.0, unit: ft/s, omega_rad_s: 1.0}
V:     {waveform: cos, amplitude: 5.0, unit: ft/s^2, omega_rad_s: 1.0}
alpha: {waveform: sin, amplitude: 0.3, unit: deg/s, omega_rad_s: 1.0}
theta: {waveform: sin, amplitude: 0.3, unit: deg/s, omega_rad_s: 1.0}
Q:     {waveform: sin, amplitude: 0.5, unit: deg/s^2, omega_rad_s: 1.0}
)",
                                              "dist.yaml");
  const Disturbance d = load_disturbance(s);
  const double t = 0.7;
  const State f = d.evaluate(t);
  EXPECT_DOUBLE_EQ(f(kH), 2.0 * std::sin(t));
  EXPECT_DOUBLE_EQ(f(kV), 5.0 * std::cos(t));
  EXPECT_DOUBLE_EQ(f(kAlpha), 0.3 * kDegToRad * std::sin(t));
  EXPECT_DOUBLE_EQ(f(kQ), 0.5 * kDegToRad * std::sin(t));
  EXPECT_EQ(f(kEta1), 0.0);
  Disturbance off = d;
  off.enabled = false;
  EXPECT_TRUE(off.evaluate(t).isZero());
}

TEST(Disturbance, WrongUnitForStateIsNamed) {
  try {
    load_disturbance(config::Section::from_string(
        "enabled: true\nalpha: {waveform: sin, amplitude: 1, unit: ft/s, omega_rad_s: 1}\n",
        "dist.yaml"));
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(
        std::string(e.what()).find("key 'alpha.unit' = 'ft/s': expected one of: rad/s, deg/s"),
        std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fahv::model
