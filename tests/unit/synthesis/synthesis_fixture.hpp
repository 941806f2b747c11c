// Shared helpers of the synthesis tests: the nominal run (computed once),
// temporary folders and design files derived from config/design.yaml.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <string>

#include "fahv/synthesis/pipeline.hpp"

namespace fahv::synthesis::test {

std::filesystem::path vehicle_file();
std::filesystem::path design_file();
SynthesisOptions nominal_options();
/// run_synthesis(nominal_options()), computed once per process.
const SynthesisReport& nominal();
/// A fresh empty folder under the build tree, unique per test.
std::filesystem::path temp_dir(const std::string& name);
/// config/design.yaml parsed, edited by `edit`, written to `file`.
void write_design(const std::filesystem::path& file, const std::function<void(YAML::Node&)>& edit);
/// The same edit, as text for config::Section::from_string.
std::string design_text(const std::function<void(YAML::Node&)>& edit);

}  // namespace fahv::synthesis::test
