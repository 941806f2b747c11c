// The programs' shared behaviour, run as a user runs them: one exit-code table
// (fahv/app/exit_codes.hpp), usage errors as code 2 with the program's name,
// fahv_config's view of the configuration, fahv_bag on a run folder, and a
// gains file made for another vehicle refused by the runtime.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../recording/test_support.hpp"
#include "fahv/app/exit_codes.hpp"

namespace fahv::app {
namespace {

namespace fs = std::filesystem;
using recording::testing::fresh_dir;
using recording::testing::quote;
using recording::testing::run_command;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

TEST(Programs, ConfigToolPrintsTheExitCodeTable) {
  const auto r = run_command(quote(FAHV_CONFIG_TOOL) + " exit-codes");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const auto& c : kExitCodes) {
    const std::string line = "FAHV_EXIT_" + std::string(c.name) + "=" + std::to_string(c.code);
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  }
}

TEST(Programs, ConfigToolGetsScalarsAndNamesMissingKeys) {
  const std::string sim = FAHV_CONFIG_DIR "/sim.yaml";
  auto r = run_command(quote(FAHV_CONFIG_TOOL) + " get " + quote(sim) + " controller.name");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, "asmc\n");
  r = run_command(quote(FAHV_CONFIG_TOOL) + " get " + quote(sim) + " controller.nope", true);
  EXPECT_EQ(r.exit_code, kExitUsage) << r.out;
  EXPECT_NE(r.out.find("key 'controller.nope'"), std::string::npos) << r.out;
  r = run_command(quote(FAHV_CONFIG_TOOL) + " get " + quote(sim) + " controller", true);
  EXPECT_EQ(r.exit_code, kExitUsage) << r.out;
  EXPECT_NE(r.out.find("expected a scalar"), std::string::npos) << r.out;
}

TEST(Programs, ConfigToolSnapshotIsSelfContained) {
  const auto dir = fresh_dir("snapshot");
  const auto r = run_command(quote(FAHV_CONFIG_TOOL) + " snapshot " +
                                 quote(FAHV_CONFIG_DIR "/sim.yaml") + " " + quote(dir.string()),
                             true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(read(dir / "vehicle.yaml"), read(FAHV_CONFIG_DIR "/vehicle.yaml"));
  EXPECT_EQ(read(dir / "design.yaml"), read(FAHV_CONFIG_DIR "/design.yaml"));
  const std::string sim = read(dir / "sim.yaml");
  EXPECT_NE(sim.find("\nvehicle_file: vehicle.yaml"), std::string::npos) << sim;
  EXPECT_NE(sim.find("\ndesign_file: design.yaml"), std::string::npos) << sim;
  const auto check =
      run_command(quote(FAHV_CONFIG_TOOL) + " check " + quote((dir / "sim.yaml").string()), true);
  EXPECT_EQ(check.exit_code, 0) << check.out;
}

TEST(Programs, UsageErrorsExitTwoWithTheProgramsName) {
  for (const std::string exe :
       {FAHV_INPROCESS, FAHV_PLANT_NODE, FAHV_BAG, FAHV_CONFIG_TOOL, FAHV_SYNTHESIS_TOOL}) {
    const auto r = run_command(quote(exe) + " --no-such-option", true);
    EXPECT_EQ(r.exit_code, kExitUsage) << exe << "\n" << r.out;
    EXPECT_NE(r.out.find(fs::path(exe).filename().string() + ": usage error"), std::string::npos)
        << r.out;
  }
  const auto h = run_command(
      quote(FAHV_INPROCESS) + " --horizon -5 --gains " + quote(FAHV_CONFIG_DIR "/sim.yaml"), true);
  EXPECT_EQ(h.exit_code, kExitUsage) << h.out;
}

TEST(Programs, BagTakesARunFolderOrAFileAndNamesWhatIsMissing) {
  const auto dir = fresh_dir("bag_dir");
  auto r = run_command(quote(FAHV_BAG) + " info " + quote(dir.string()), true);
  EXPECT_EQ(r.exit_code, kExitUsage) << r.out;
  EXPECT_NE(r.out.find("a folder without recording.mcap"), std::string::npos) << r.out;
  r = run_command(quote(FAHV_BAG) + " info " + quote((dir / "none.mcap").string()), true);
  EXPECT_EQ(r.exit_code, kExitUsage) << r.out;
  EXPECT_NE(r.out.find("no such file or run folder"), std::string::npos) << r.out;
}

// The gains were synthesized for the shipped vehicle; a plant flying a vehicle
// file with other content must refuse them before step 0, naming both files.
TEST(Programs, RuntimeRefusesGainsMadeForAnotherVehicle) {
  const auto dir = fresh_dir("other_vehicle");
  const auto gains = dir / "gains.yaml";
  auto r =
      run_command(quote(FAHV_SYNTHESIS_TOOL) + " --quiet --out " + quote(gains.string()), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // Another vehicle: the shipped one with one parameter changed.
  std::string vehicle = read(FAHV_CONFIG_DIR "/vehicle.yaml");
  vehicle += "\n# edited: not the vehicle the gains were made for\n";
  std::ofstream(dir / "vehicle.yaml") << vehicle;
  std::string sim = read(FAHV_CONFIG_DIR "/sim.yaml");
  const auto sub = [&](const std::string& key, const std::string& line) {
    const auto at = sim.find("\n" + key + ":");
    ASSERT_NE(at, std::string::npos) << key;
    sim.replace(at + 1, sim.find('\n', at + 1) - at - 1, line);
  };
  sub("vehicle_file", "vehicle_file: vehicle.yaml");
  sub("design_file", "design_file: " FAHV_CONFIG_DIR "/design.yaml");
  std::ofstream(dir / "sim.yaml") << sim;
  r = run_command(quote(FAHV_INPROCESS) + " --quiet --horizon 0.01 --config " +
                      quote((dir / "sim.yaml").string()) + " --gains " + quote(gains.string()),
                  true);
  EXPECT_EQ(r.exit_code, kExitUsage) << r.out;
  EXPECT_NE(r.out.find("made for another vehicle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find((dir / "vehicle.yaml").string()), std::string::npos) << r.out;
  // The same gains with the shipped vehicle fly.
  r = run_command(
      quote(FAHV_INPROCESS) + " --quiet --horizon 0.01 --gains " + quote(gains.string()), true);
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

}  // namespace
}  // namespace fahv::app
