// What the recorder adds so that its recording is a ROS 2 Jazzy bag
// (fahv/recording/rosbag2_metadata.hpp): the run's time base, the "rosbag2"
// Metadata record and metadata.yaml beside the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "fahv/recording/mcap_writer.hpp"

namespace fahv::recorder_node {

/// The system clock (CLOCK_REALTIME) in ns since the Unix epoch.
std::uint64_t wall_clock_ns();

/// metadata.yaml in the folder of the MCAP file.
std::filesystem::path metadata_yaml_path(const std::filesystem::path& mcap);

/// Throws recording::McapError (EEXIST) when metadata.yaml exists beside the
/// MCAP file and may not be replaced, before anything is recorded.
void check_metadata_yaml_free(const std::filesystem::path& mcap, bool overwrite);

/// Writes the time-base record (at the first stamped sample, so that a file
/// cut short by a crash still has it).
void add_time_base_record(recording::McapWriter& writer, std::uint64_t epoch_ns);

/// The Metadata record that lists every writer seen on a fahvsim topic: key
/// "source.NNN" = recording::SourceReport::summary_line() (what was recorded
/// from it and what refused, and why), "refused_samples" = their total,
/// "flight_id" = the flight's id.
inline constexpr std::string_view kSourcesRecord = "fahvsim_sources";

/// Writes the "rosbag2" record, `custom` added to its custom_data; call last
/// before close().
void add_rosbag2_record(recording::McapWriter& writer, std::uint64_t epoch_ns,
                        const std::map<std::string, std::string>& custom = {});

/// Writes metadata.yaml for the closed file (a temporary file renamed into
/// place), `custom` added to its custom_data.
void write_metadata_yaml(const recording::McapWriter& writer, std::uint64_t epoch_ns,
                         const std::map<std::string, std::string>& custom = {});

}  // namespace fahv::recorder_node
