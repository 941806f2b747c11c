#include "fahv/model/vehicle_params.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "fahv/config/yaml_reader.hpp"

namespace fahv::model {
namespace {

namespace fs = std::filesystem;

// Writes the shipped vehicle file, altered by `edit`, to a temporary file and
// returns the ConfigError message of loading it ("" if it loaded).
std::string load_error(const std::function<void(YAML::Node&)>& edit, const std::string& tag) {
  YAML::Node root = YAML::LoadFile(FAHV_CONFIG_DIR "/vehicle.yaml");
  edit(root);
  const fs::path file = fs::temp_directory_path() / ("fahv_vehicle_" + tag + ".yaml");
  {
    std::ofstream out(file);
    out << root;
  }
  try {
    load_vehicle_params(file);
  } catch (const config::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << "message must name the file: " << msg;
    fs::remove(file);
    return msg;
  }
  fs::remove(file);
  return "";
}

void expect_contains(const std::string& msg, const std::string& part) {
  EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
}

TEST(VehicleParams, ShippedFileLoadsWithMethodValues) {
  const VehicleParams p = load_vehicle_params(FAHV_CONFIG_DIR "/vehicle.yaml");
  EXPECT_EQ(p.m, 300.0);
  EXPECT_EQ(p.Iyy, 5.0e5);
  EXPECT_EQ(p.hs, 21358.0);
  EXPECT_EQ(p.beta[0], -3.7693e5);
  EXPECT_EQ(p.beta[7], -1.0090e2);
  EXPECT_EQ(p.omega1, 16.5);
  EXPECT_EQ(p.N2_delta_e, -1247.0);
  EXPECT_EQ(p.psi1, 0.0);
  EXPECT_EQ(p.psi2, 0.0);
}

TEST(VehicleParams, MissingKeyIsNamed) {
  const auto msg =
      load_error([](YAML::Node& r) { r["aerodynamics"].remove("CL_alpha"); }, "missing");
  expect_contains(msg, "missing key 'aerodynamics.CL_alpha'");
}

TEST(VehicleParams, MissingSectionIsNamed) {
  const auto msg = load_error([](YAML::Node& r) { r.remove("elastic"); }, "missing_section");
  expect_contains(msg, "missing key 'elastic'");
}

TEST(VehicleParams, UnknownKeyIsNamed) {
  const auto msg =
      load_error([](YAML::Node& r) { r["aerodynamics"]["CL_alhpa"] = 4.6773; }, "unknown");
  expect_contains(msg, "unknown key 'aerodynamics.CL_alhpa'");
}

TEST(VehicleParams, UnknownTopLevelKeyIsNamed) {
  const auto msg = load_error([](YAML::Node& r) { r["extra"] = 1; }, "unknown_top");
  expect_contains(msg, "unknown key 'extra'");
}

TEST(VehicleParams, NonFiniteValueIsNamed) {
  const auto msg = load_error([](YAML::Node& r) { r["propulsion"]["beta3"] = ".nan"; }, "nan");
  expect_contains(msg, "key 'propulsion.beta3' = '.nan'");
  expect_contains(msg, "not finite");
  const auto msg2 = load_error([](YAML::Node& r) { r["geometry"]["zT"] = ".inf"; }, "inf");
  expect_contains(msg2, "key 'geometry.zT' = '.inf'");
}

TEST(VehicleParams, NonNumberIsNamed) {
  const auto msg =
      load_error([](YAML::Node& r) { r["aerodynamics"]["CD_0"] = "abc"; }, "nonnumber");
  expect_contains(
      msg, "key 'aerodynamics.CD_0' = 'abc': expected a number in [-1000, 1000] (per rad^n)");
}

struct PositiveCase {
  const char* section;
  const char* key;
  const char* range;  // "min, max] unit" of the message
};

class VehicleParamsPositive : public ::testing::TestWithParam<PositiveCase> {};

TEST_P(VehicleParamsPositive, NonPositiveValueIsNamed) {
  const auto c = GetParam();
  for (const char* value : {"0", "-1.5"}) {
    const auto msg = load_error([&](YAML::Node& r) { r[c.section][c.key] = value; },
                                std::string("pos_") + c.key);
    expect_contains(msg, std::string("key '") + c.section + "." + c.key + "' = '" + value +
                             "': expected a number in [" + c.range);
  }
}

INSTANTIATE_TEST_SUITE_P(
    EachPositiveParameter, VehicleParamsPositive,
    ::testing::Values(PositiveCase{"mass_properties", "m", "1, 1e+06] slug/ft"},
                      PositiveCase{"mass_properties", "Iyy", "1, 1e+10] slug*ft^2/ft"},
                      PositiveCase{"geometry", "S", "0.01, 10000] ft^2/ft"},
                      PositiveCase{"geometry", "cbar", "0.01, 10000] ft"},
                      PositiveCase{"environment", "hs", "100, 1e+06] ft"},
                      PositiveCase{"elastic", "omega1", "0.01, 10000] rad/s"},
                      PositiveCase{"elastic", "omega2", "0.01, 10000] rad/s"}),
    [](const auto& info) { return std::string(info.param.key); });

TEST(VehicleParams, NegativeDampingRatioIsNamed) {
  for (const char* key : {"zeta1", "zeta2"}) {
    const auto msg =
        load_error([&](YAML::Node& r) { r["elastic"][key] = -0.01; }, std::string("zeta_") + key);
    expect_contains(msg, std::string("key 'elastic.") + key + "' = '-0.01'");
    expect_contains(msg, "expected a number in [0, 10] (damping ratio)");
  }
}

TEST(VehicleParams, ZeroDampingIsAccepted) {
  EXPECT_EQ(load_error([](YAML::Node& r) { r["elastic"]["zeta1"] = 0.0; }, "zeta_zero"), "");
}

TEST(VehicleParams, MissingFileIsNamed) {
  try {
    load_vehicle_params("/nonexistent/vehicle.yaml");
    FAIL();
  } catch (const config::ConfigError& e) {
    expect_contains(e.what(), "/nonexistent/vehicle.yaml: cannot open");
  }
}

}  // namespace
}  // namespace fahv::model
