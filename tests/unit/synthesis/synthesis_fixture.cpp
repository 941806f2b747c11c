#include "synthesis_fixture.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace fahv::synthesis::test {

std::filesystem::path vehicle_file() {
  return std::filesystem::path(FAHV_CONFIG_DIR) / "vehicle.yaml";
}
std::filesystem::path design_file() {
  return std::filesystem::path(FAHV_CONFIG_DIR) / "design.yaml";
}

SynthesisOptions nominal_options() {
  SynthesisOptions o;
  o.vehicle_file = vehicle_file();
  o.design_file = design_file();
  return o;
}

const SynthesisReport& nominal() {
  static const SynthesisReport rep = run_synthesis(nominal_options());
  return rep;
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "x";
  const std::filesystem::path d =
      std::filesystem::path(FAHV_BINARY_DIR) / "test_tmp" / "synthesis" / (test + "." + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

std::string design_text(const std::function<void(YAML::Node&)>& edit) {
  YAML::Node root = YAML::LoadFile(design_file().string());
  edit(root);
  YAML::Emitter em;
  em << root;
  return em.c_str();
}

void write_design(const std::filesystem::path& file, const std::function<void(YAML::Node&)>& edit) {
  std::ofstream(file) << design_text(edit) << "\n";
}

}  // namespace fahv::synthesis::test
