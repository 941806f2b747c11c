// fahv_bag: inspect and export fahvsim MCAP recordings.
//   fahv_bag info RUN.mcap [--recover]
//   fahv_bag export RUN.mcap --csv DIR [--topic /fahv/plant/state ...] [--recover]
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fahv_bag: inspect (info) and export (export --csv) fahvsim MCAP recordings"};
  app.require_subcommand(1);

  std::string info_file;
  bool info_recover = false;
  auto* info = app.add_subcommand(
      "info", "Print topics, types, message counts, duration and chunks of a recording");
  info->add_option("file", info_file, "MCAP file")->required();
  info->add_flag("--recover", info_recover, "Ignore the summary and scan the data section");

  std::string export_file;
  std::string csv_dir;
  std::vector<std::string> topics;
  bool export_recover = false;
  auto* exp =
      app.add_subcommand("export", "Export every topic of a recording to CSV, one file per topic");
  exp->add_option("file", export_file, "MCAP file")->required();
  exp->add_option("--csv", csv_dir, "Output folder (created if missing)")->required();
  exp->add_option("--topic", topics, "Export only this topic (repeatable)");
  exp->add_flag("--recover", export_recover, "Ignore the summary and scan the data section");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*info) return fahv::bag::run_info(info_file, info_recover, std::cout);
    return fahv::bag::run_export(export_file, csv_dir, topics, export_recover, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "fahv_bag: " << e.what() << '\n';
    return 1;
  }
}
