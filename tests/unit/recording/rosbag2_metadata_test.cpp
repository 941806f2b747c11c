// The rosbag2 bag metadata (ROS 2 Jazzy, rosbag2 0.26, bag metadata version 9)
// written into an MCAP file and into metadata.yaml, read back and checked field
// by field as rosbag2_storage's YAML decoder (version 9) reads them.
#include "fahv/recording/rosbag2_metadata.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>

#include "fahv/recording/mcap_reader.hpp"
#include "fahv/recording/mcap_writer.hpp"
#include "test_files.hpp"

namespace fahv::recording {
namespace {

using testing::payload;
using testing::unit_dir;

// As fahv/transport writes it for a reliable keep-all writer.
const char* kQos =
    "- history: keep_all\n  depth: 0\n  reliability: reliable\n  durability: volatile\n"
    "  deadline:\n    sec: 9223372036\n    nsec: 854775807\n"
    "  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n"
    "  liveliness: automatic\n"
    "  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n"
    "  avoid_ros_namespace_conventions: false\n";
constexpr std::uint64_t kStart = 1'797'000'000'000'000'000ULL;  // a 2026 epoch time

// rmw_qos_*_policy_from_str accepts these (anything else decodes to UNKNOWN,
// and the player then drops the topic).
void expect_rmw_qos(const YAML::Node& q) {
  ASSERT_TRUE(q.IsSequence());
  ASSERT_EQ(q.size(), 1u);
  const auto p = q[0];
  EXPECT_TRUE(
      (std::set<std::string>{"keep_last", "keep_all"}.count(p["history"].as<std::string>())));
  EXPECT_TRUE(
      (std::set<std::string>{"reliable", "best_effort"}.count(p["reliability"].as<std::string>())));
  EXPECT_TRUE((std::set<std::string>{"volatile", "transient_local"}.count(
      p["durability"].as<std::string>())));
  EXPECT_EQ(p["liveliness"].as<std::string>(), "automatic");
  EXPECT_EQ(p["depth"].as<int>(), 0);
  for (const char* d : {"deadline", "lifespan", "liveliness_lease_duration"}) {
    EXPECT_EQ(p[d]["sec"].as<std::uint64_t>(), 9223372036ULL) << d;
    EXPECT_EQ(p[d]["nsec"].as<std::uint64_t>(), 854775807ULL) << d;
  }
  EXPECT_FALSE(p["avoid_ros_namespace_conventions"].as<bool>());
}

// Every field rosbag2_storage's convert<BagMetadata>::decode reads for version 9.
void expect_bag_metadata(const YAML::Node& m) {
  EXPECT_EQ(m["version"].as<int>(), 9);
  EXPECT_EQ(m["storage_identifier"].as<std::string>(), "mcap");
  EXPECT_EQ(m["duration"]["nanoseconds"].as<std::uint64_t>(), 2'000'000ULL);
  EXPECT_EQ(m["starting_time"]["nanoseconds_since_epoch"].as<std::uint64_t>(), kStart);
  EXPECT_EQ(m["message_count"].as<std::uint64_t>(), 3u);
  const auto topics = m["topics_with_message_count"];
  ASSERT_TRUE(topics.IsSequence());
  ASSERT_EQ(topics.size(), 2u);
  const auto t0 = topics[0]["topic_metadata"];
  EXPECT_EQ(t0["name"].as<std::string>(), "/fahv/plant/state");
  EXPECT_EQ(t0["type"].as<std::string>(), "fahv_msgs/msg/PlantState");
  EXPECT_EQ(t0["serialization_format"].as<std::string>(), "cdr");
  expect_rmw_qos(t0["offered_qos_profiles"]);
  EXPECT_EQ(t0["type_description_hash"].as<std::string>(), "RIHS01_abc");
  EXPECT_EQ(topics[0]["message_count"].as<std::uint64_t>(), 2u);
  EXPECT_EQ(topics[1]["topic_metadata"]["name"].as<std::string>(), "/clock");
  EXPECT_EQ(topics[1]["topic_metadata"]["type_description_hash"].as<std::string>(), "");
  EXPECT_EQ(topics[1]["message_count"].as<std::uint64_t>(), 1u);
  EXPECT_EQ(m["compression_format"].as<std::string>(), "");
  EXPECT_EQ(m["compression_mode"].as<std::string>(), "");
  ASSERT_EQ(m["relative_file_paths"].size(), 1u);
  EXPECT_EQ(m["relative_file_paths"][0].as<std::string>(), "recording.mcap");
  ASSERT_EQ(m["files"].size(), 1u);
  const auto f = m["files"][0];
  EXPECT_EQ(f["path"].as<std::string>(), "recording.mcap");
  EXPECT_EQ(f["starting_time"]["nanoseconds_since_epoch"].as<std::uint64_t>(), kStart);
  EXPECT_EQ(f["duration"]["nanoseconds"].as<std::uint64_t>(), 2'000'000ULL);
  EXPECT_EQ(f["message_count"].as<std::uint64_t>(), 3u);
  ASSERT_TRUE(m["custom_data"].IsMap());
  EXPECT_EQ(m["custom_data"]["sim_time_epoch_ns"].as<std::string>(), std::to_string(kStart));
  EXPECT_EQ(m["ros_distro"].as<std::string>(), "jazzy");
}

TEST(Rosbag2Metadata, RecordAndMetadataYamlHoldTheJazzyFields) {
  const auto dir = unit_dir("rosbag2_meta");
  const auto file = dir / "recording.mcap";
  BagInfo info;
  {
    McapWriter w(file);
    const auto s = w.add_schema("fahv_msgs/msg/PlantState", "ros2msg", "uint64 step\n");
    const auto c = w.add_schema("rosgraph_msgs/msg/Clock", "ros2msg", "int32 x\n");
    const auto a =
        w.add_channel(s, "/fahv/plant/state", "cdr",
                      {{"offered_qos_profiles", kQos}, {"topic_type_hash", "RIHS01_abc"}});
    const auto b = w.add_channel(c, "/clock", "cdr", {{"offered_qos_profiles", kQos}});
    w.add_metadata(kTimeBaseRecord, {{kTimeBaseKey, std::to_string(kStart)}});
    w.write(a, 1, kStart, kStart, payload(20, 1));
    w.write(b, 1, kStart + 1'000'000, kStart + 1'000'000, payload(20, 2));
    w.write(a, 2, kStart + 2'000'000, kStart + 2'000'000, payload(20, 3));
    info = bag_info_from_mcap(w.schemas(), w.channels(), w.statistics(), "recording.mcap");
    info.custom_data[kTimeBaseKey] = std::to_string(kStart);
    w.add_metadata(kRosbag2MetadataName, rosbag2_metadata_record(info));
    w.close();
  }
  const McapReader r(file);
  ASSERT_EQ(r.summary().source, SummarySource::summary);
  EXPECT_EQ(r.summary().statistics.metadata_count, 2u);
  EXPECT_EQ(time_base_ns(r.summary()), kStart);
  const Metadata* m = find_metadata(r.summary(), "rosbag2");
  ASSERT_NE(m, nullptr) << "found through the summary's MetadataIndex";
  EXPECT_EQ(m->metadata.size(), 2u);
  EXPECT_EQ(m->metadata.at("ROS_DISTRO"), "jazzy");
  expect_bag_metadata(YAML::Load(m->metadata.at("serialized_metadata")));
  // The channel's own QoS text parses as the same sequence (rosbag2 reads it
  // with the record's version, 9).
  expect_rmw_qos(YAML::Load(r.summary().channels.at(1).metadata.at("offered_qos_profiles")));

  // A recovery scan (no summary) finds the records in the data section too.
  const McapReader scan(file, ReadMode::force_recovery);
  ASSERT_NE(find_metadata(scan.summary(), "rosbag2"), nullptr);
  EXPECT_EQ(time_base_ns(scan.summary()), kStart);

  const YAML::Node yaml = YAML::Load(metadata_yaml_file(info));
  ASSERT_TRUE(yaml["rosbag2_bagfile_information"].IsMap());
  EXPECT_EQ(yaml.size(), 1u);
  expect_bag_metadata(yaml["rosbag2_bagfile_information"]);
  std::filesystem::remove_all(dir);
}

TEST(Rosbag2Metadata, NoTimeBaseInOldRecordings) {
  const auto dir = unit_dir("rosbag2_old");
  {
    McapWriter w(dir / "a.mcap");
    w.add_metadata(kTimeBaseRecord, {{kTimeBaseKey, "12x"}});
  }
  EXPECT_FALSE(time_base_ns(McapReader(dir / "a.mcap").summary()));
  { McapWriter w(dir / "b.mcap"); }
  EXPECT_FALSE(time_base_ns(McapReader(dir / "b.mcap").summary()));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fahv::recording
