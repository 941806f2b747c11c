// What every fahvsim program does around its command line: parse it with
// CLI11 and map CLI11's outcomes onto the project's exit codes (CLI11's own
// numbers, 105-109, never leave a program), and the DDS domain default from
// ROS_DOMAIN_ID, as ROS 2 nodes do.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>

#include "fahv/app/exit_codes.hpp"

namespace fahv::app {

/// Parses argv into `app`. Returns nothing when the program should go on;
/// kExitOk after --help (printed), kExitUsage after a usage error (printed as
/// "<program>: usage error: ..." with a pointer to --help).
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv);

/// A CLI11 check: a finite number in [min, max] (NaN and infinities refused,
/// which CLI::Range lets through); the message names the range and the unit.
CLI::Validator finite_range(double min, double max, const std::string& unit);

/// The DDS domain when no --domain is given: ROS_DOMAIN_ID if set (must be an
/// integer in [0, 232], else a usage error naming the variable), else 0.
int default_domain_id();

/// Adds --domain (default: default_domain_id()) to `app`.
void add_domain_option(CLI::App& app, int& domain_id);

/// Runs `body`, mapping exceptions to exit codes: config::ConfigError ->
/// kExitUsage ("<program>: configuration error: ..."), any other exception ->
/// kExitInternal ("<program>: ..."). `body` returns the exit code itself.
int run_guarded(const std::string& program, const std::function<int()>& body);

}  // namespace fahv::app
