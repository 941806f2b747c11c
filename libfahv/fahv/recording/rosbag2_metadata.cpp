#include "fahv/recording/rosbag2_metadata.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace fahv::recording {
namespace {

YAML::Node nanoseconds(std::uint64_t ns) {
  YAML::Node n;
  n["nanoseconds"] = ns;
  return n;
}

YAML::Node since_epoch(std::uint64_t ns) {
  YAML::Node n;
  n["nanoseconds_since_epoch"] = ns;
  return n;
}

YAML::Node qos_sequence(const BagTopic& t) {
  if (t.offered_qos_profiles.empty()) return YAML::Node(YAML::NodeType::Sequence);
  YAML::Node q = YAML::Load(t.offered_qos_profiles);
  if (!q.IsSequence())
    throw std::runtime_error("The offered_qos_profiles of topic " + t.name +
                             " is not a YAML sequence.");
  return q;
}

YAML::Node bag_metadata_node(const BagInfo& info) {
  YAML::Node n;
  n["version"] = kBagMetadataVersion;
  n["storage_identifier"] = "mcap";
  n["duration"] = nanoseconds(info.duration_ns);
  n["starting_time"] = since_epoch(info.starting_time_ns);
  n["message_count"] = info.message_count;
  YAML::Node topics(YAML::NodeType::Sequence);
  for (const BagTopic& t : info.topics) {
    YAML::Node meta;
    meta["name"] = t.name;
    meta["type"] = t.type;
    meta["serialization_format"] = t.serialization_format;
    meta["offered_qos_profiles"] = qos_sequence(t);
    meta["type_description_hash"] = t.type_description_hash;
    YAML::Node entry;
    entry["topic_metadata"] = meta;
    entry["message_count"] = t.message_count;
    topics.push_back(entry);
  }
  n["topics_with_message_count"] = topics;
  n["compression_format"] = "";
  n["compression_mode"] = "";
  YAML::Node paths(YAML::NodeType::Sequence);
  paths.push_back(info.relative_file_path);
  n["relative_file_paths"] = paths;
  YAML::Node file;
  file["path"] = info.relative_file_path;
  file["starting_time"] = since_epoch(info.starting_time_ns);
  file["duration"] = nanoseconds(info.duration_ns);
  file["message_count"] = info.message_count;
  YAML::Node files(YAML::NodeType::Sequence);
  files.push_back(file);
  n["files"] = files;
  YAML::Node custom(YAML::NodeType::Map);
  for (const auto& [k, v] : info.custom_data) custom[k] = v;
  n["custom_data"] = custom;
  n["ros_distro"] = info.ros_distro;
  return n;
}

}  // namespace

BagInfo bag_info_from_mcap(const std::vector<Schema>& schemas, const std::vector<Channel>& channels,
                           const Statistics& statistics, const std::string& relative_file_path) {
  BagInfo info;
  info.message_count = statistics.message_count;
  if (statistics.message_count > 0) {
    info.starting_time_ns = statistics.message_start_time;
    info.duration_ns = statistics.message_end_time - statistics.message_start_time;
  }
  info.relative_file_path = relative_file_path;
  for (const Channel& c : channels) {
    BagTopic t;
    t.name = c.topic;
    for (const Schema& s : schemas)
      if (s.id == c.schema_id) t.type = s.name;
    t.serialization_format = c.message_encoding;
    if (auto it = c.metadata.find("offered_qos_profiles"); it != c.metadata.end())
      t.offered_qos_profiles = it->second;
    if (auto it = c.metadata.find("topic_type_hash"); it != c.metadata.end())
      t.type_description_hash = it->second;
    if (auto it = statistics.channel_message_counts.find(c.id);
        it != statistics.channel_message_counts.end())
      t.message_count = it->second;
    info.topics.push_back(std::move(t));
  }
  return info;
}

std::optional<std::uint64_t> time_base_ns(const McapSummary& summary) {
  const Metadata* m = find_metadata(summary, kTimeBaseRecord);
  if (m == nullptr) return std::nullopt;
  const auto it = m->metadata.find(kTimeBaseKey);
  if (it == m->metadata.end() || it->second.empty() ||
      it->second.find_first_not_of("0123456789") != std::string::npos || it->second.size() > 19)
    return std::nullopt;
  return std::stoull(it->second);
}

std::string bag_metadata_yaml(const BagInfo& info) {
  return YAML::Dump(bag_metadata_node(info)) + "\n";
}

std::string metadata_yaml_file(const BagInfo& info) {
  YAML::Node root;
  root["rosbag2_bagfile_information"] = bag_metadata_node(info);
  return YAML::Dump(root) + "\n";
}

std::map<std::string, std::string> rosbag2_metadata_record(const BagInfo& info) {
  return {{"serialized_metadata", bag_metadata_yaml(info)}, {"ROS_DISTRO", info.ros_distro}};
}

}  // namespace fahv::recording
