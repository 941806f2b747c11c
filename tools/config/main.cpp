// fahv_config: configuration files as the project's own reader sees them, for
// scripts (fly.sh) that must not parse YAML by hand.
//   fahv_config check SIM.yaml            validate a run configuration (strict)
//   fahv_config get FILE KEY.PATH         print one scalar, e.g. controller.name
//   fahv_config snapshot SIM.yaml DIR     copy the run configuration and the
//                                         vehicle and design files it names into
//                                         DIR, the copy pointing at the copies
//   fahv_config exit-codes                the exit-code table as shell variables
// Exit codes: fahv/app/exit_codes.hpp (2: a bad file, key or value, named).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "fahv/app/command_line.hpp"
#include "fahv/config/yaml_reader.hpp"
#include "fahv/run/run_config.hpp"

namespace {

namespace fs = std::filesystem;
using fahv::config::ConfigError;
using fahv::config::Section;

std::string get_scalar(const fs::path& file, const std::string& dotted) {
  Section s = Section::load_file(file);
  std::string rest = dotted;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    s = s.section(rest.substr(0, dot));
    rest = rest.substr(dot + 1);
  }
  if (!s.has(rest)) s.fail(rest, "missing");
  if (!s.node()[rest].IsScalar()) s.fail(rest, "expected a scalar value (not a list or a map)");
  return s.string(rest);
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot read");
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

// The run configuration's text with its top-level `key:` line replaced, so the
// copy keeps every comment; exactly one such line must exist.
std::string replace_top_level(const std::string& text, const std::string& key,
                              const std::string& line, const fs::path& file) {
  std::istringstream in(text);
  std::string out, l;
  int found = 0;
  while (std::getline(in, l)) {
    if (l.rfind(key + ":", 0) == 0) {
      l = line;
      ++found;
    }
    out += l + "\n";
  }
  if (found != 1)
    throw ConfigError(file.string() + ": key '" + key +
                      "': expected exactly one top-level line, found " + std::to_string(found));
  return out;
}

void snapshot(const fs::path& sim, const fs::path& dir) {
  const auto rc = fahv::run::load_run_config(sim);  // strict: refuse before copying
  fs::create_directories(dir);
  fs::copy_file(rc.vehicle_file, dir / "vehicle.yaml", fs::copy_options::overwrite_existing);
  fs::copy_file(rc.design_file, dir / "design.yaml", fs::copy_options::overwrite_existing);
  std::string text = read_text(sim);
  text = replace_top_level(text, "vehicle_file",
                           "vehicle_file: vehicle.yaml   # copied by fahv_config snapshot", sim);
  text = replace_top_level(text, "design_file",
                           "design_file: design.yaml     # copied by fahv_config snapshot", sim);
  write_text(dir / "sim.yaml", text);
  fahv::run::load_run_config(dir / "sim.yaml");  // the copy reads as the original did
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fahv_config: read fahvsim configuration files for scripts", "fahv_config"};
  app.require_subcommand(1);
  std::string file, key, dir;
  auto* check = app.add_subcommand("check", "validate a run configuration (sim.yaml)");
  check->add_option("file", file, "run configuration")->required()->check(CLI::ExistingFile);
  auto* get = app.add_subcommand("get", "print one scalar value");
  get->add_option("file", file, "YAML file")->required()->check(CLI::ExistingFile);
  get->add_option("key", key, "dotted key path, e.g. controller.name")->required();
  auto* snap = app.add_subcommand("snapshot", "copy a run configuration and its files into DIR");
  snap->add_option("file", file, "run configuration")->required()->check(CLI::ExistingFile);
  snap->add_option("dir", dir, "destination folder (created)")->required();
  auto* codes = app.add_subcommand("exit-codes", "print the exit-code table as shell variables");
  if (auto code = fahv::app::parse_command_line(app, argc, argv)) return *code;

  return fahv::app::run_guarded("fahv_config", [&] {
    if (*check) {
      fahv::run::load_run_config(file);
    } else if (*get) {
      std::cout << get_scalar(file, key) << "\n";
    } else if (*snap) {
      snapshot(file, dir);
    } else if (*codes) {
      for (const auto& c : fahv::app::kExitCodes)
        std::cout << "FAHV_EXIT_" << c.name << "=" << c.code << "  # " << c.meaning << "\n";
    }
    return static_cast<int>(fahv::app::kExitOk);
  });
}
