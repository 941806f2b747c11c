// fahv_bag: inspect and export fahvsim MCAP recordings.
//   fahv_bag info RUN.mcap|RUN_DIR [--recover]
//   fahv_bag export RUN.mcap|RUN_DIR --csv DIR [--topic /fahv/plant/state ...] [--recover]
//   fahv_bag recover IN.mcap|RUN_DIR OUT.mcap   rewrite a cut recording, indexed
// A run folder (fly.sh's) stands for its recording.mcap.
// Exit codes: fahv/app/exit_codes.hpp (2: no such file or a bad option).
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "fahv/app/command_line.hpp"
#include "fahv/config/yaml_reader.hpp"

namespace {

// A run folder names its recording; a file is taken as it is.
std::filesystem::path recording_of(const std::filesystem::path& arg) {
  if (!std::filesystem::is_directory(arg)) {
    if (!std::filesystem::is_regular_file(arg))
      throw fahv::config::ConfigError(arg.string() +
                                      ": no such file or run folder (expected an MCAP file or "
                                      "a run folder with recording.mcap)");
    return arg;
  }
  const auto file = arg / "recording.mcap";
  if (!std::filesystem::is_regular_file(file))
    throw fahv::config::ConfigError(arg.string() +
                                    ": a folder without recording.mcap (expected an MCAP file "
                                    "or a run folder)");
  return file;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fahv_bag: inspect (info) and export (export --csv) fahvsim MCAP recordings",
               "fahv_bag"};
  app.require_subcommand(1);

  std::string info_file;
  bool info_recover = false;
  auto* info = app.add_subcommand(
      "info", "Print topics, types, message counts, duration and chunks of a recording");
  info->add_option("file", info_file, "MCAP file or run folder")->required();
  info->add_flag("--recover", info_recover, "Ignore the summary and scan the data section");

  std::string export_file;
  std::string csv_dir;
  std::vector<std::string> topics;
  bool export_recover = false;
  auto* exp =
      app.add_subcommand("export", "Export every topic of a recording to CSV, one file per topic");
  exp->add_option("file", export_file, "MCAP file or run folder")->required();
  exp->add_option("--csv", csv_dir, "Output folder (created if missing)")->required();
  exp->add_option("--topic", topics, "Export only this topic (repeatable)");
  exp->add_flag("--recover", export_recover, "Ignore the summary and scan the data section");

  std::string recover_in, recover_out;
  auto* rec = app.add_subcommand(
      "recover", "Rewrite a recording cut short (no footer) as a complete, indexed MCAP file");
  rec->add_option("in", recover_in, "MCAP file or run folder")->required();
  rec->add_option("out", recover_out, "MCAP file to write (must not exist)")->required();

  if (auto code = fahv::app::parse_command_line(app, argc, argv)) return *code;
  return fahv::app::run_guarded("fahv_bag", [&] {
    if (*info) return fahv::bag::run_info(recording_of(info_file), info_recover, std::cout);
    if (*rec) return fahv::bag::run_recover(recording_of(recover_in), recover_out, std::cout);
    return fahv::bag::run_export(recording_of(export_file), csv_dir, topics, export_recover,
                                 std::cout);
  });
}
