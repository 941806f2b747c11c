// fahv_config: configuration files as the project's own reader sees them, for
// scripts (fly.sh) that must not parse YAML by hand.
//   fahv_config check SIM.yaml [--case C] [--controller N] [--horizon S] [--gains G]
//                                         validate a run configuration (strict) with
//                                         the options a flight would override it
//                                         with; with --gains, also the gains file
//                                         exactly as every node checks it, and the
//                                         controller's settings against those gains
//                                         as controller_node configures it
//   fahv_config get FILE KEY.PATH         print one scalar, e.g. controller.name
//   fahv_config steps SIM.yaml [--horizon S] [--set K=V]...
//                                         print "LAST_STEP LOOKAHEAD": the flight's
//                                         last step and the reference's look-ahead
//                                         in steps, as the nodes compute them (what
//                                         fly.sh hands recorder_node)
//   fahv_config snapshot SIM.yaml DIR     copy the run configuration and the
//                                         vehicle and design files it names into
//                                         DIR, the copy pointing at the copies
//   fahv_config exit-codes                the exit-code table as shell variables
//   fahv_config schema [--markdown]       the configuration reference: every key of
//                                         sim.yaml, vehicle.yaml, design.yaml and campaigns with
//                                         type, unit, range, default and doc (the
//                                         markdown is docs/configuration.md)
// Exit codes: fahv/app/exit_codes.hpp (2: a bad file, key or value, named).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "fahv/app/command_line.hpp"
#include "fahv/campaign/campaign_file.hpp"
#include "fahv/config/yaml_reader.hpp"
#include "fahv/flight/controller_process.hpp"
#include "fahv/flight/flight_inputs.hpp"
#include "fahv/flight/run_config.hpp"
#include "fahv/flight/run_snapshot.hpp"
#include "fahv/model/vehicle_params.hpp"
#include "fahv/synthesis/design_config.hpp"

namespace {

namespace fs = std::filesystem;
using fahv::config::ConfigError;
using fahv::config::Section;

std::string get_scalar(const fs::path& file, const std::string& dotted,
                       const fahv::config::Overrides& overrides) {
  Section s = Section::load_file(file, overrides);
  std::string rest = dotted;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    s = s.section(rest.substr(0, dot));
    rest = rest.substr(dot + 1);
  }
  if (!s.has(rest)) s.fail(rest, "missing");
  if (!s.node()[rest].IsScalar()) s.fail(rest, "expected a scalar value (not a list or a map)");
  return s.string(rest);
}

// One table per document, from the declared schemas.
std::string reference_text(bool markdown) {
  struct Doc {
    const char* title;
    const char* what;
    std::vector<fahv::config::ParamDoc> rows;
  };
  const std::vector<Doc> docs = {
      {"sim.yaml", "the run configuration (--config; --set KEY.PATH=VALUE)",
       fahv::flight::run_config_reference()},
      {"vehicle.yaml", "the vehicle (--set vehicle.KEY.PATH=VALUE)",
       fahv::model::vehicle_schema().document()},
      {"design.yaml", "the synthesis design (--set design.KEY.PATH=VALUE)",
       fahv::synthesis::design_config_reference()},
      {"campaign files (config/campaigns/*.yaml)",
       "a campaign for fahv_campaign; <...> in a key stands for any name of its kind",
       fahv::campaign::campaign_reference()},
  };
  std::ostringstream o;
  const auto cell = [](std::string t) {
    std::string out;
    for (char c : t) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  if (markdown) {
    o << "# Configuration reference\n\n"
      << "Generated from the declared parameter schemas by `build/bin/fahv_config schema "
         "--markdown`; a test fails when this file differs from that output. Every key can "
         "be set on the command line of every program that reads the file with "
         "`--set KEY.PATH=VALUE` (vehicle and design keys prefixed `vehicle.` and `design.`), "
         "and in a campaign's `overrides:` block; the value is checked exactly as the file's "
         "own. An empty default means the key is required. Units: ft, slug, s, lbf, rad "
         "unless the key or the unit column says otherwise.\n";
    for (const auto& d : docs) {
      o << "\n## " << d.title << "\n\n"
        << d.what << ".\n\n"
        << "| key | type | unit | range | default | description |\n"
        << "|---|---|---|---|---|---|\n";
      for (const auto& r : d.rows) {
        o << "| `" << r.key << "` | " << cell(r.type) << " | " << cell(r.unit) << " | "
          << cell(r.range) << " | " << cell(r.default_text) << " | " << cell(r.doc) << " |\n";
      }
    }
  } else {
    for (const auto& d : docs) {
      o << "# " << d.title << ": " << d.what << "\n";
      for (const auto& r : d.rows) {
        o << r.key << "  " << r.type;
        if (!r.unit.empty()) o << "  unit " << r.unit;
        if (!r.range.empty()) o << "  range " << r.range;
        o << "  default " << (r.default_text.empty() ? "(required)" : r.default_text) << "  -- "
          << r.doc << "\n";
      }
    }
  }
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fahv_config: read fahvsim configuration files for scripts", "fahv_config"};
  app.require_subcommand(1);
  std::string file, key, dir;
  auto* check = app.add_subcommand("check", "validate a run configuration (sim.yaml)");
  // The flight options of the nodes (run/flight_inputs.hpp): the same checks.
  fahv::flight::FlightArgs flight;
  check->add_option("file", flight.config_file, "run configuration")
      ->required()
      ->check(CLI::ExistingFile);
  check->add_option("--gains", flight.gains_file, "also check this gains file as the nodes do")
      ->check(CLI::ExistingFile);
  check->add_option("--case", flight.reference_case, "case1 | case2");
  check->add_option("--controller", flight.controller, "controller name");
  check->add_option("--horizon", flight.horizon_s, "horizon, s")
      ->check(fahv::app::finite_range(fahv::flight::kMinControlPeriod_s,
                                      fahv::flight::kMaxHorizon_s, "s"));
  fahv::flight::add_set_option(*check, flight.set);
  auto* get = app.add_subcommand("get", "print one scalar value");
  get->add_option("file", file, "YAML file")->required()->check(CLI::ExistingFile);
  get->add_option("key", key, "dotted key path, e.g. controller.name")->required();
  std::vector<std::string> get_set;
  fahv::flight::add_set_option(*get, get_set);
  auto* steps = app.add_subcommand("steps", "print the flight's last step and look-ahead");
  fahv::flight::FlightArgs steps_flight;
  steps->add_option("file", steps_flight.config_file, "run configuration")
      ->required()
      ->check(CLI::ExistingFile);
  steps->add_option("--horizon", steps_flight.horizon_s, "horizon, s")
      ->check(fahv::app::finite_range(fahv::flight::kMinControlPeriod_s,
                                      fahv::flight::kMaxHorizon_s, "s"));
  fahv::flight::add_set_option(*steps, steps_flight.set);
  auto* schema = app.add_subcommand("schema", "print the configuration reference");
  bool markdown = false;
  schema->add_flag("--markdown", markdown, "as docs/configuration.md");
  auto* snap = app.add_subcommand("snapshot", "copy a run configuration and its files into DIR");
  snap->add_option("file", file, "run configuration")->required()->check(CLI::ExistingFile);
  snap->add_option("dir", dir, "destination folder (created)")->required();
  auto* codes = app.add_subcommand("exit-codes", "print the exit-code table as shell variables");
  if (auto code = fahv::app::parse_command_line(app, argc, argv)) return *code;

  return fahv::app::run_guarded("fahv_config", [&] {
    if (*check) {
      if (flight.gains_file.empty()) {
        // The vehicle and design files too, with their --set (what fly.sh will
        // hand synthesis_tool), so that a bad override leaves no run folder.
        const auto rc = fahv::flight::load_flight_config(flight);
        fahv::model::load_vehicle_params(rc.vehicle_file, rc.vehicle_overrides);
        fahv::synthesis::load_design_config(rc.design_file, rc.design_overrides);
      } else {
        const fahv::flight::FlightInputs in = fahv::flight::load_flight_inputs(flight);
        // The controller as controller_node makes it: its settings are checked
        // against the gains and the control period there (e.g. asmc_integral's
        // gains section, its reaching gain).
        fahv::flight::ControllerProcess controller(in.config, in.gains);
      }
    } else if (*get) {
      // The --set of the file's own keys (those of a flight's sim.yaml).
      auto overrides = fahv::flight::parse_set_options(get_set);
      fahv::config::take_prefixed(overrides, "vehicle");
      fahv::config::take_prefixed(overrides, "design");
      std::cout << get_scalar(file, key, overrides) << "\n";
    } else if (*steps) {
      const fahv::flight::RunConfig rc = fahv::flight::load_flight_config(steps_flight);
      std::cout << rc.loop.num_steps() << " " << rc.loop.reference_lookahead_steps() << "\n";
    } else if (*schema) {
      std::cout << reference_text(markdown);
    } else if (*snap) {
      fahv::flight::snapshot_run_config(file, dir);
    } else if (*codes) {
      for (const auto& c : fahv::app::kExitCodes)
        std::cout << "FAHV_EXIT_" << c.name << "=" << c.code << "  # " << c.meaning << "\n";
    }
    return static_cast<int>(fahv::app::kExitOk);
  });
}
