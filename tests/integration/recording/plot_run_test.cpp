// fahv_bag export on a synthetic recording, then scripts/plot_run.sh on its CSVs.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "synthetic_run.hpp"
#include "test_support.hpp"

namespace fahv::recording::testing {
namespace {

std::string first_line(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(PlotRun, ExportThenPlotWritesEveryFigure) {
  const auto dir = fresh_dir("plot");
  const auto file = dir / "run.mcap";
  {
    McapWriter w(file);
    SyntheticRun run(w);
    for (std::uint64_t k = 0; k < 300; ++k) run.step(k);
  }
  const auto exp = run_command(quote(FAHV_BAG) + " export " + quote(file.string()) + " --csv " +
                                   quote((dir / "csv").string()),
                               true);
  ASSERT_EQ(exp.exit_code, 0) << exp.out;
  const auto plant_header = first_line(dir / "csv" / "fahv_plant_state.csv");
  EXPECT_EQ(
      plant_header.rfind(
          "log_time [s],stamp.sec,stamp.nanosec,step,t [s],x.h [ft],x.V [ft/s],x.alpha [rad]", 0),
      0U)
      << plant_header;
  EXPECT_NE(first_line(dir / "csv" / "fahv_control.csv").find("controller [-]"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "csv" / "clock.csv"));

  const std::string script = std::string(FAHV_SOURCE_DIR) + "/scripts/plot_run.sh";
  const auto plot = run_command(quote(script) + " " + quote(dir.string()), true);
  ASSERT_EQ(plot.exit_code, 0) << plot.out;
  for (const char* name : {"velocity", "altitude", "velocity_error", "altitude_error", "angles",
                           "inputs", "sliding_surface", "rho_hat"})
    for (const char* ext : {".png", ".svg"}) {
      const auto p = dir / "plots" / (std::string(name) + ext);
      ASSERT_TRUE(std::filesystem::exists(p)) << p;
      EXPECT_GT(std::filesystem::file_size(p), 1000U) << p;
    }

  // A missing CSV is a clear error naming the file.
  std::filesystem::remove(dir / "csv" / "fahv_reference.csv");
  const auto missing = run_command(quote(script) + " " + quote(dir.string()), true);
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.out.find("missing CSV file"), std::string::npos) << missing.out;
  EXPECT_NE(missing.out.find("fahv_reference.csv"), std::string::npos) << missing.out;
  std::filesystem::remove_all(dir);
}

TEST(PlotRun, BagInfoOnTruncatedFileSaysRecovery) {
  const auto dir = fresh_dir("info");
  const auto file = dir / "run.mcap";
  McapWriterOptions opt;
  opt.chunk_size = 4096;
  {
    McapWriter w(file, opt);
    SyntheticRun run(w);
    for (std::uint64_t k = 0; k < 200; ++k) run.step(k);
  }
  const auto full = run_command(quote(FAHV_BAG) + " info " + quote(file.string()), true);
  ASSERT_EQ(full.exit_code, 0) << full.out;
  EXPECT_NE(full.out.find("summary section"), std::string::npos) << full.out;
  EXPECT_NE(full.out.find("Count: 200"), std::string::npos) << full.out;
  EXPECT_NE(full.out.find("zstd"), std::string::npos) << full.out;
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  const auto cut = run_command(quote(FAHV_BAG) + " info " + quote(file.string()), true);
  ASSERT_EQ(cut.exit_code, 0) << cut.out;
  EXPECT_NE(cut.out.find("RECOVERY"), std::string::npos) << cut.out;
  const auto bad =
      run_command(quote(FAHV_BAG) + " info " + quote((dir / "nope.mcap").string()), true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.out.find("nope.mcap"), std::string::npos) << bad.out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fahv::recording::testing
