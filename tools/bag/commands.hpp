#pragma once
// The fahv_bag subcommands. Each returns the process exit code and throws
// std::exception (message naming the file) on errors.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace fahv::bag {

// Prints topics, types, counts, duration, time range, compression and chunks.
int run_info(const std::filesystem::path& file, bool force_recovery, std::ostream& out);

// Writes one CSV per topic (file name from the topic: /fahv/plant/state ->
// fahv_plant_state.csv) into dir. topics: only these (all when empty).
int run_export(const std::filesystem::path& file, const std::filesystem::path& dir,
               const std::vector<std::string>& topics, bool force_recovery, std::ostream& out);

}  // namespace fahv::bag
