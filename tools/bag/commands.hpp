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

// Rewrites the readable part of `in` (e.g. cut by kill -9 of the recorder) as
// a complete, indexed MCAP file `out_file` (which must not exist).
int run_recover(const std::filesystem::path& in, const std::filesystem::path& out_file,
                std::ostream& out);

}  // namespace fahv::bag
