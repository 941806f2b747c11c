#pragma once
// What makes a fahvsim recording a rosbag2 bag for ROS 2 Jazzy (rosbag2 0.26,
// bag metadata version 9, rosbag2_storage_mcap):
//   * the MCAP Metadata record named "rosbag2" with the keys
//     "serialized_metadata" (the BagMetadata YAML; its `version: 9` tells the
//     reader that the QoS enums in `offered_qos_profiles` are strings) and
//     "ROS_DISTRO" (read by Humble and Iron);
//   * `metadata.yaml` beside the .mcap (`rosbag2_bagfile_information:` then
//     the same BagMetadata, `offered_qos_profiles` as a YAML sequence), which
//     makes the folder a bag folder for `ros2 bag info/play FOLDER`.
// compression_format and compression_mode stay empty: they name rosbag2's own
// file or message compression; MCAP chunk compression is transparent to it.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fahv/recording/mcap_reader.hpp"
#include "fahv/recording/mcap_records.hpp"

namespace fahv::recording {

inline constexpr int kBagMetadataVersion = 9;
inline constexpr const char* kRosDistro = "jazzy";
inline constexpr const char* kRosbag2MetadataName = "rosbag2";

/// fahvsim's time base: MCAP log time = sim_time_epoch_ns + simulated time (the
/// message stamps). The recorder writes it in the Metadata record "fahvsim"
/// as soon as it knows it (and in the bag's custom_data).
inline constexpr const char* kTimeBaseRecord = "fahvsim";
inline constexpr const char* kTimeBaseKey = "sim_time_epoch_ns";

/// The time base of a recording; nullopt for one made before it existed
/// (log time = simulated time) or a malformed value.
std::optional<std::uint64_t> time_base_ns(const McapSummary& summary);

struct BagTopic {
  std::string name;                   // ROS name, "/fahv/plant/state"
  std::string type;                   // "fahv_msgs/msg/PlantState"
  std::string serialization_format;   // "cdr"
  std::string offered_qos_profiles;   // the channel's YAML text (a sequence)
  std::string type_description_hash;  // "RIHS01_…" or ""
  std::uint64_t message_count = 0;
};

struct BagInfo {
  std::uint64_t starting_time_ns = 0;  // ns since the Unix epoch (first log time)
  std::uint64_t duration_ns = 0;       // last log time - first
  std::uint64_t message_count = 0;
  std::vector<BagTopic> topics;
  std::string relative_file_path;  // the .mcap, relative to the bag folder
  std::map<std::string, std::string> custom_data;
  std::string ros_distro = kRosDistro;
};

/// The bag as a closed or closing MCAP file describes it (schemas give the
/// types, channels their QoS and hash metadata, statistics the counts and times).
BagInfo bag_info_from_mcap(const std::vector<Schema>& schemas, const std::vector<Channel>& channels,
                           const Statistics& statistics, const std::string& relative_file_path);

/// The BagMetadata YAML document (what rosbag2 stores as serialized_metadata).
std::string bag_metadata_yaml(const BagInfo& info);

/// The contents of metadata.yaml.
std::string metadata_yaml_file(const BagInfo& info);

/// The "rosbag2" Metadata record's map.
std::map<std::string, std::string> rosbag2_metadata_record(const BagInfo& info);

}  // namespace fahv::recording
