#pragma once
// Runs tools/npm/verify_mcap.mjs; fails the test (never skips) when node or the
// npm packages are missing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fahv::recording::testing {

inline std::filesystem::path npm_dir() {
  return std::filesystem::path(FAHV_SOURCE_DIR) / "tools" / "npm";
}

inline void require_npm_reader() {
  ASSERT_FALSE(std::string(FAHV_NODE).empty())
      << "node was not found when CMake configured this build: install nodejs (scripts/setup.sh) "
         "and reconfigure.";
  ASSERT_TRUE(std::filesystem::exists(npm_dir() / "node_modules" / "@mcap" / "core"))
      << "The npm MCAP reader is not installed: run 'npm ci' in " << npm_dir().string()
      << " (scripts/setup.sh does).";
}

inline CommandResult run_node_verifier(const std::filesystem::path& file,
                                       const std::vector<std::string>& args) {
  std::string cmd = quote(FAHV_NODE) + " " + quote((npm_dir() / "verify_mcap.mjs").string()) + " " +
                    quote(file.string());
  for (const auto& a : args) cmd += " " + quote(a);
  const auto err = std::filesystem::temp_directory_path() /
                   ("fahv_verify_" + std::to_string(::getpid()) + ".err");
  CommandResult r = run_command(cmd + " 2>" + quote(err.string()));
  if (r.exit_code != 0) {
    std::ifstream in(err);
    r.out = "verify_mcap.mjs failed (exit " + std::to_string(r.exit_code) +
            "): " + std::string(std::istreambuf_iterator<char>(in), {}) + r.out.substr(0, 2000);
  }
  std::filesystem::remove(err);
  return r;
}

}  // namespace fahv::recording::testing
