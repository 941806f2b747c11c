// The checks that a gains file belongs to the files in use.
#include "fahv/gains/provenance.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fahv/config/yaml_reader.hpp"
#include "fahv/gains/file_hash.hpp"

namespace fahv::gains {
namespace {

namespace fs = std::filesystem;

fs::path write_file(const std::string& name, const std::string& text) {
  // One folder per test: ctest runs these tests in parallel processes.
  const fs::path dir =
      fs::temp_directory_path() /
      ("fahv_provenance_test_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const Gains& g, const fs::path& vehicle) {
  try {
    require_made_for_vehicle(g, "gains.yaml", vehicle);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GainsProvenance, AcceptsTheVehicleItWasMadeFrom) {
  const fs::path vehicle = write_file("vehicle_a.yaml", "m: 1.0\n");
  Gains g;
  g.inputs["vehicle_file"] = vehicle.string();
  g.inputs["vehicle_sha256"] = sha256_file(vehicle);
  EXPECT_EQ(error_of(g, vehicle), "");
  // Same content under another name is the same vehicle.
  EXPECT_EQ(error_of(g, write_file("copy_of_a.yaml", "m: 1.0\n")), "");
}

TEST(GainsProvenance, RefusesAnotherVehicleNamingBothFilesAndHashes) {
  const fs::path a = write_file("vehicle_a.yaml", "m: 1.0\n");
  const fs::path b = write_file("vehicle_b.yaml", "m: 1.1\n");
  Gains g;
  g.inputs["vehicle_file"] = a.string();
  g.inputs["vehicle_sha256"] = sha256_file(a);
  const std::string e = error_of(g, b);
  EXPECT_NE(e.find("gains.yaml: made for another vehicle"), std::string::npos) << e;
  EXPECT_NE(e.find(a.string() + " (sha256 " + sha256_file(a) + ")"), std::string::npos) << e;
  EXPECT_NE(e.find(b.string() + " (sha256 " + sha256_file(b) + ")"), std::string::npos) << e;
}

TEST(GainsProvenance, RefusesGainsWithoutAVehicleHash) {
  Gains g;
  const std::string e = error_of(g, write_file("vehicle_a.yaml", "m: 1.0\n"));
  EXPECT_NE(e.find("records no 'vehicle_sha256'"), std::string::npos) << e;
}

TEST(GainsProvenance, CompareInputsNamesTheFirstMismatch) {
  Gains g;
  g.inputs = {{"design_sha256", "d1"}, {"vehicle_sha256", "v1"}};
  EXPECT_TRUE(compare_inputs(g, "g.yaml", {{"vehicle_sha256", "v1"}}).fresh);
  const auto stale = compare_inputs(g, "g.yaml", {{"design_sha256", "d2"}});
  EXPECT_FALSE(stale.fresh);
  EXPECT_EQ(stale.reason, "g.yaml is not fresh: 'design_sha256' differs (recorded d1, now d2)");
  const auto missing = compare_inputs(g, "g.yaml", {{"trim_h_ft", "85000"}});
  EXPECT_FALSE(missing.fresh);
  EXPECT_EQ(missing.reason, "g.yaml is not fresh: it records no 'trim_h_ft'");
}

}  // namespace
}  // namespace fahv::gains
