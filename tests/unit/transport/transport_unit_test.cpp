// fahv::transport without DDS traffic: QoS values, rosbag2 QoS YAML, conversions, topics.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "fahv/node/message_conversion.hpp"
#include "fahv/transport/batch_codec.hpp"
#include "fahv/transport/transport.hpp"

using namespace fahv::transport;
namespace fdds = eprosima::fastdds::dds;

TEST(TransportTopics, NamesFollowRos2Conventions) {
  for (const TopicInfo& t : topic::all) {
    EXPECT_EQ(t.dds_name, "rt" + std::string(t.ros_name));
    const std::string ros_type(t.ros_type);
    const auto a = ros_type.find('/'), b = ros_type.rfind('/');
    EXPECT_EQ(t.dds_type, ros_type.substr(0, a) + "::msg::dds_::" + ros_type.substr(b + 1) + "_");
    EXPECT_EQ(find_topic(t.dds_name)->ros_name, t.ros_name);
    EXPECT_EQ(find_topic(t.ros_name)->dds_name, t.dds_name);
  }
  EXPECT_FALSE(find_topic("/nope").has_value());
  EXPECT_EQ(topic::clock.publisher, node::plant);
  EXPECT_EQ(topic::control.publisher, node::controller);
}

TEST(TransportTopics, BatchFeedsAreHiddenAndCarryTheirPerStepTopic) {
  for (const topic::BatchFeed& f : topic::batch_feeds) {
    const TopicInfo& b = f.batch;
    EXPECT_EQ(b.dds_name, "rt" + std::string(b.ros_name));
    EXPECT_NE(b.ros_name.find("/_batch/"), std::string_view::npos) << b.ros_name;
    const TopicInfo& per_step = f.per_step;
    EXPECT_EQ(topic::batch_feed_of(per_step)->dds_name, b.dds_name);
    EXPECT_EQ(b.publisher, per_step.publisher);
    EXPECT_EQ(std::string(b.ros_type), std::string(per_step.ros_type) + "Batch");
    EXPECT_EQ(b.qos, QosProfile::batch);
    EXPECT_EQ(find_topic(b.ros_name)->dds_name, b.dds_name);
  }
  EXPECT_EQ(fahv_msgs::msg::PlantStateBatchPubSubType().getName(),
            topic::plant_state_batch.dds_type);
  EXPECT_EQ(fahv_msgs::msg::ReferenceBatchPubSubType().getName(), topic::reference_batch.dds_type);
  EXPECT_EQ(fahv_msgs::msg::ControlBatchPubSubType().getName(), topic::control_batch.dds_type);
}

TEST(TransportTopics, NameMappingOfAnyTopicAgreesWithTheTable) {
  for (const TopicInfo& t : std::vector<TopicInfo>{
           topic::plant_state, topic::reference, topic::control, topic::clock,
           topic::plant_state_batch, topic::control_batch, topic::reference_batch}) {
    EXPECT_EQ(dds_name_of(t.ros_name), t.dds_name);
    EXPECT_EQ(dds_name_of(t.dds_name), t.dds_name);
    EXPECT_EQ(ros_name_of(t.dds_name), t.ros_name);
  }
  EXPECT_EQ(dds_name_of("/extra/topic"), "rt/extra/topic");
  EXPECT_EQ(dds_name_of("extra"), "rt/extra");
  EXPECT_EQ(ros_name_of("rt/extra"), "/extra");
  EXPECT_EQ(ros_name_of("plain_dds_name"), "plain_dds_name");
}

// --namespaced: every observable topic of a flight moves under /fahv/<flight>,
// the monitor topics too (two namespaced flights once shared
// rt/fahv/monitor/...), and nothing else moves.
TEST(TransportTopics, NamespacedFlightMovesEveryOneOfItsObservableTopics) {
  std::vector<TopicInfo> own(topic::all.begin(), topic::all.end());
  for (const auto& f : topic::batch_feeds) own.push_back(f.batch);
  for (const auto& f : topic::monitor_feeds) own.push_back(f.monitor);
  ASSERT_EQ(own.size(), 10u);
  std::set<std::string> alpha, bravo;
  for (const TopicInfo& t : own) {
    EXPECT_TRUE(is_flight_topic(t.dds_name)) << t.dds_name;
    EXPECT_FALSE(is_flight_topic(t.ros_name)) << t.ros_name << ": a DDS name is expected";
    const std::string a = namespaced_topic_name(t.dds_name, "alpha");
    EXPECT_TRUE(a.starts_with("rt/fahv/alpha/")) << a;
    alpha.insert(a);
    bravo.insert(namespaced_topic_name(t.dds_name, "bravo"));
  }
  EXPECT_EQ(alpha.size(), own.size());
  for (const std::string& b : bravo) EXPECT_EQ(alpha.count(b), 0u) << b;
  EXPECT_EQ(namespaced_topic_name("rt/fahv/plant/state", "alpha"), "rt/fahv/alpha/plant/state");
  EXPECT_EQ(namespaced_topic_name("rt/clock", "alpha"), "rt/fahv/alpha/clock");
  EXPECT_EQ(namespaced_topic_name("rt/fahv/_batch/control", "f1"), "rt/fahv/f1/_batch/control");
  EXPECT_EQ(namespaced_topic_name("rt/fahv/monitor/reference", "f1"),
            "rt/fahv/f1/monitor/reference");
  // Lockstep-lane names (partitioned by flight, never seen by ROS 2) and
  // other programs' topics keep their names.
  for (const std::string& name :
       {lane_topic_name(topic::plant_state.dds_name, Lane::lockstep), std::string("rt/other/x"),
        std::string("rt/fahv/alpha/plant/state"), std::string("ros_discovery_info")}) {
    EXPECT_FALSE(is_flight_topic(name)) << name;
    EXPECT_EQ(namespaced_topic_name(name, "alpha"), name);
  }
}

TEST(TransportTopics, LockstepLaneNamesAreOffTheRosNamesAndMapBack) {
  for (const TopicInfo& t :
       std::vector<TopicInfo>{topic::plant_state, topic::control, topic::clock}) {
    const std::string lane = lane_topic_name(t.dds_name, Lane::lockstep);
    EXPECT_FALSE(lane.starts_with("rt/")) << lane;
    EXPECT_EQ(topic_of_lane_name(lane), t.dds_name);
    EXPECT_EQ(lane_topic_name(t.dds_name, Lane::observable), t.dds_name);
    EXPECT_EQ(topic_of_lane_name(t.dds_name), t.dds_name);
  }
  EXPECT_EQ(lane_topic_name("rt/fahv/control", Lane::lockstep), "fahv_lockstep/fahv/control");
}

TEST(TransportBatches, SplitGivesEachSampleAsItsOwnWriterSerializesIt) {
  fahv_msgs::msg::PlantStateBatch batch;
  batch.count(3);
  for (std::uint32_t i = 0; i < 3; ++i) {
    auto& s = batch.samples()[i];
    s.step(100 + i);
    s.t(0.001 * (100 + i));
    s.stamp(fahv::node::to_time(s.t()));
    s.x()[0] = 85000.0 + i;
    s.status(i == 2 ? 1 : 0);
  }
  fahv_msgs::msg::PlantStateBatchPubSubType batch_type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(batch_type.m_typeSize);
  ASSERT_TRUE(batch_type.serialize(&batch, &payload));
  const auto* b = reinterpret_cast<const std::byte*>(payload.data);
  const std::vector<std::byte> cdr(b, b + payload.length);

  const auto parts = split_batch(topic::plant_state_batch.dds_type, cdr);
  ASSERT_EQ(parts.size(), 3u);
  fahv_msgs::msg::PlantStatePubSubType sample_type;
  for (std::uint32_t i = 0; i < 3; ++i) {
    eprosima::fastrtps::rtps::SerializedPayload_t one(sample_type.m_typeSize);
    ASSERT_TRUE(sample_type.serialize(&batch.samples()[i], &one));
    const auto* o = reinterpret_cast<const std::byte*>(one.data);
    EXPECT_EQ(parts[i], std::vector<std::byte>(o, o + one.length)) << "sample " << i;
  }
}

TEST(TransportBatches, MalformedBatchesAreClearErrors) {
  EXPECT_THROW(split_batch("fahv_msgs::msg::dds_::PlantState_", {}), std::runtime_error);
  try {
    split_batch(topic::control_batch.dds_type, std::vector<std::byte>(3));
    FAIL() << "a 3-byte ControlBatch was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fahv_msgs::msg::dds_::ControlBatch_"), std::string::npos)
        << e.what();
  }
  fahv_msgs::msg::ControlBatch batch;
  batch.count(65);
  fahv_msgs::msg::ControlBatchPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(&batch, &payload));
  const auto* b = reinterpret_cast<const std::byte*>(payload.data);
  try {
    split_batch(topic::control_batch.dds_type, std::vector<std::byte>(b, b + payload.length));
    FAIL() << "count 65 was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("count 65; expected at most 64"), std::string::npos)
        << e.what();
  }
}

TEST(TransportTopics, RegisteredTypeNamesMatchTopics) {
  EXPECT_EQ(fahv_msgs::msg::PlantStatePubSubType().getName(), topic::plant_state.dds_type);
  EXPECT_EQ(fahv_msgs::msg::ReferencePubSubType().getName(), topic::reference.dds_type);
  EXPECT_EQ(fahv_msgs::msg::ControlPubSubType().getName(), topic::control.dds_type);
  EXPECT_EQ(rosgraph_msgs::msg::ClockPubSubType().getName(), topic::clock.dds_type);
  EXPECT_EQ(std::string(builtin_interfaces::msg::TimePubSubType().getName()),
            "builtin_interfaces::msg::dds_::Time_");
}

TEST(TransportTypes, AreBoundedSoDataSharingApplies) {
  EXPECT_TRUE(fahv_msgs::msg::PlantStatePubSubType().is_bounded());
  EXPECT_TRUE(fahv_msgs::msg::ReferencePubSubType().is_bounded());
  EXPECT_TRUE(fahv_msgs::msg::ControlPubSubType().is_bounded());
  EXPECT_TRUE(rosgraph_msgs::msg::ClockPubSubType().is_bounded());
  // Fixed CDR sizes: a sample's size is its type's (the 4-byte encapsulation aside).
  EXPECT_EQ(fahv_msgs::msg::PlantState::getCdrSerializedSize(fahv_msgs::msg::PlantState()),
            8u + 8 + 8 + 72 + 16 + 16 + 1);
  EXPECT_EQ(fahv_msgs::msg::Control::getCdrSerializedSize(fahv_msgs::msg::Control()),
            8u + 8 + 8 + 16 + 16 + 8 + 16);
  EXPECT_GE(fahv_msgs::msg::PlantStatePubSubType().m_typeSize, 4u + 129u);
}

TEST(TransportQos, LockstepIsReliableVolatileKeepAllBounded) {
  const auto w = writer_qos(QosProfile::lockstep);
  const auto r = reader_qos(QosProfile::lockstep);
  for (const auto* rel : {&w.reliability(), &r.reliability()})
    EXPECT_EQ(rel->kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(r.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(w.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(r.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(w.resource_limits().max_samples, kLockstepMaxSamples);
  EXPECT_EQ(r.resource_limits().max_samples, kLockstepMaxSamples);
  EXPECT_EQ(w.publish_mode().kind, fdds::SYNCHRONOUS_PUBLISH_MODE);
  EXPECT_EQ(w.data_sharing().kind(), fdds::DataSharingKind::OFF);
  EXPECT_EQ(w.reliable_writer_qos().times.heartbeatPeriod.nanosec, 20000000u);
  EXPECT_EQ(w.endpoint().history_memory_policy, eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE);
  EXPECT_EQ(w.reliability().max_blocking_time.seconds, kLockstepMaxBlocking.count());
}

TEST(TransportQos, ReferenceIsReliableAsynchronousAndNeverHoldsTheWriter) {
  EXPECT_EQ(topic::reference.qos, QosProfile::lookahead);
  EXPECT_EQ(topic::plant_state.qos, QosProfile::lockstep);
  EXPECT_EQ(topic::control.qos, QosProfile::lockstep);
  const auto w = writer_qos(QosProfile::lookahead);
  const auto lockstep = writer_qos(QosProfile::lockstep);
  EXPECT_EQ(w.publish_mode().kind, fdds::ASYNCHRONOUS_PUBLISH_MODE);
  EXPECT_EQ(w.reliability().kind, lockstep.reliability().kind);
  EXPECT_EQ(w.resource_limits().max_samples, lockstep.resource_limits().max_samples);
  // Observable-lane writers keep their last max_samples: a reader that does
  // not keep up loses its oldest samples instead of holding write().
  EXPECT_EQ(lockstep.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(w.history().depth, lockstep.resource_limits().max_samples);
  EXPECT_EQ(reader_qos(QosProfile::lookahead).history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_NE(
      offered_qos_profiles_yaml(QosProfile::lookahead).find("history: keep_last\n  depth: 8192"),
      std::string::npos);
  const auto batch = writer_qos(QosProfile::batch);
  EXPECT_EQ(batch.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(batch.history().depth, kBatchMaxSamples);
  EXPECT_NE(describe_qos(QosProfile::lookahead).find("publish mode: asynchronous"),
            std::string::npos);
}

TEST(TransportQos, ClockIsReliableSoTheReferenceCanPaceOnIt) {
  EXPECT_EQ(topic::clock.qos, QosProfile::lockstep);
}

TEST(TransportQos, BestEffortIsKeepLast1) {
  const auto w = writer_qos(QosProfile::best_effort);
  const auto r = reader_qos(QosProfile::best_effort);
  EXPECT_EQ(w.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(r.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(w.history().depth, 1);
  EXPECT_EQ(r.history().depth, 1);
  EXPECT_EQ(w.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
}

TEST(TransportQos, OfferedQosProfilesYamlIsRosbag2Style) {
  const std::string lockstep = offered_qos_profiles_yaml(QosProfile::lockstep);
  const std::string best_effort = offered_qos_profiles_yaml(QosProfile::best_effort);
  EXPECT_EQ(
      lockstep.rfind(
          "- history: keep_all\n  depth: 0\n  reliability: reliable\n  durability: volatile\n", 0),
      0u)
      << lockstep;
  EXPECT_EQ(best_effort.rfind("- history: keep_last\n  depth: 1\n  reliability: best_effort\n  "
                              "durability: volatile\n",
                              0),
            0u)
      << best_effort;
  for (const char* key : {"deadline:", "lifespan:", "liveliness: automatic",
                          "liveliness_lease_duration:", "avoid_ros_namespace_conventions: false",
                          "sec: 9223372036", "nsec: 854775807"}) {
    EXPECT_NE(lockstep.find(key), std::string::npos) << key;
  }
  EXPECT_NE(describe_qos(QosProfile::lockstep).find("reliability: reliable"), std::string::npos);
  EXPECT_NE(describe_qos(QosProfile::best_effort).find("keep last 1"), std::string::npos);
}
