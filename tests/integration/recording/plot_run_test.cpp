// fahv_bag export on a synthetic recording, then scripts/plot_run.sh on its CSVs.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "synthetic_run.hpp"
#include "test_support.hpp"

namespace fahv::recording::testing {
namespace {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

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
  const std::string plot_cmd = quote(script) + " " + quote(dir.string());

  // Without summary.json: the controller comes from the control CSV, the case is
  // unknown, the trim is the first plant sample.
  const auto bare = run_command(plot_cmd, true);
  ASSERT_EQ(bare.exit_code, 0) << bare.out;
  EXPECT_NE(bare.out.find("trim V0 = 7702.08 ft/s, h0 = 85000 ft (the first plant sample"),
            std::string::npos)
      << bare.out;
  EXPECT_NE(read_file(dir / "plots" / "velocity.svg").find("unknown, controller asmc"),
            std::string::npos);

  // With summary.json and gains.yaml, as a run folder of scripts/fly.sh has them.
  {
    std::ofstream(dir / "summary.json") << "{\n  \"controller\": \"asmc\",\n  \"case\": "
                                           "\"case2\",\n  \"mode\": \"distributed\"\n}\n";
    std::ofstream(dir / "gains.yaml") << "schema: \"x\"\nx_trim: [85000.5, 7702.5, 0.0315, 0.0315, "
                                         "0, 0, 0, 0, 0]  # h ft, V ft/s\n";
  }
  const auto plot = run_command(plot_cmd, true);
  ASSERT_EQ(plot.exit_code, 0) << plot.out;
  EXPECT_NE(plot.out.find("trim V0 = 7702.5 ft/s, h0 = 85000.5 ft (x_trim of"), std::string::npos)
      << plot.out;
  // The paper's layout: velocity and altitude each a two-panel figure (change
  // from trim against command and reference, and the tracking error).
  for (const char* name :
       {"velocity", "altitude", "angles", "inputs", "sliding_surface", "rho_hat"}) {
    for (const char* ext : {".png", ".svg"}) {
      const auto p = dir / "plots" / (std::string(name) + ext);
      ASSERT_TRUE(std::filesystem::exists(p)) << p;
      EXPECT_GT(std::filesystem::file_size(p), 1000U) << p;
    }
    // Every title names the case and the controller.
    const auto svg = read_file(dir / "plots" / (std::string(name) + ".svg"));
    EXPECT_NE(svg.find("case2, controller asmc"), std::string::npos) << name;
  }
  const auto velocity = read_file(dir / "plots" / "velocity.svg");
  for (const char* text : {"ΔV = V − V(0)", "command ΔV", "reference ΔV", "tracking error"})
    EXPECT_NE(velocity.find(text), std::string::npos) << text;
  EXPECT_NE(read_file(dir / "plots" / "angles.svg").find("γ = θ − α"), std::string::npos);
  EXPECT_NE(read_file(dir / "plots" / "rho_hat.svg").find("ρ̂"), std::string::npos);

  // A missing column is a clear error naming the file and the column.
  const auto reference_csv = dir / "csv" / "fahv_reference.csv";
  const std::string reference_text = read_file(reference_csv);
  {
    std::string cut = reference_text;
    const std::string column = "command.V_cmd [ft/s]";
    const auto at = cut.find(column);
    ASSERT_LT(at, cut.find('\n'));
    cut.replace(at, column.size(), "command.V [ft/s]");
    std::ofstream(reference_csv, std::ios::binary | std::ios::trunc) << cut;
  }
  const auto no_column = run_command(plot_cmd, true);
  EXPECT_NE(no_column.exit_code, 0);
  EXPECT_EQ(no_column.out, "plot_run.sh: the CSV file '" + (dir / "csv").string() +
                               "/fahv_reference.csv' has no column 'command.V_cmd [ft/s]'.\n");

  // A missing CSV is a clear error naming the file.
  std::filesystem::remove(reference_csv);
  const auto missing = run_command(plot_cmd, true);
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
