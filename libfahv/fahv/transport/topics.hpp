#pragma once
// The topics of fahvsim: DDS names (what goes on the wire), ROS names (what
// `ros2 topic list` and MCAP channels show), type names and publishers.
// Header-only, no Fast DDS dependency.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace fahv::transport {

// Which QoS profile a topic uses (see qos.hpp).
enum class QosProfile {
  lockstep,     // state, control, clock: reliable, lossless, synchronous
  lookahead,    // per-step topics for observers: as lockstep, asynchronous (bursts share datagrams)
  batch,        // batch feeds (up to 64 samples per message): as lookahead, fewer slots
  best_effort,  // other topics the recorder finds with a best-effort writer
};

// Which DDS partition an endpoint is in. The plant's state and the controller's
// control go out twice: once to the lockstep peer on the private lockstep lane
// (synchronous, one datagram per step, nothing else on it), and once on the
// observable lane (the default partition, what the recorder and ROS 2 tools
// see), in bursts of up to 64 samples, so observers cost the loop little.
enum class Lane {
  observable,  // default partition
  lockstep,    // partition kLockstepPartition
};
inline constexpr std::string_view kLockstepPartition = "fahv_lockstep";
// On the lockstep lane the DDS topic name also differs: "rt/fahv/plant/state"
// becomes "fahv_lockstep/fahv/plant/state". ROS 2 maps only "rt/" names to
// topics, so its tools and other vendors' ROS readers never see the lane (a
// partition alone left a second, PARTITION-incompatible publisher on the ROS
// topic).
inline constexpr std::string_view kLockstepTopicPrefix = "fahv_lockstep/";
/// The DDS topic name of `dds_name` on `lane`.
inline std::string lane_topic_name(std::string_view dds_name, Lane lane) {
  if (lane != Lane::lockstep) return std::string(dds_name);
  if (dds_name.starts_with("rt/")) dds_name.remove_prefix(3);
  return std::string(kLockstepTopicPrefix) + std::string(dds_name);
}

/// The inverse of lane_topic_name: the "rt/" name a lockstep-lane topic
/// stands for, as messages to users name it.
inline std::string topic_of_lane_name(std::string_view lane_name) {
  if (!lane_name.starts_with(kLockstepTopicPrefix)) return std::string(lane_name);
  lane_name.remove_prefix(kLockstepTopicPrefix.size());
  return "rt/" + std::string(lane_name);
}

struct TopicInfo {
  std::string_view dds_name;   // "rt/fahv/plant/state"
  std::string_view ros_name;   // "/fahv/plant/state"
  std::string_view ros_type;   // "fahv_msgs/msg/PlantState"
  std::string_view dds_type;   // "fahv_msgs::msg::dds_::PlantState_"
  std::string_view publisher;  // node that publishes it, "plant_node"
  QosProfile qos;
};

namespace node {
inline constexpr std::string_view plant = "plant_node";
inline constexpr std::string_view reference = "reference_node";
inline constexpr std::string_view controller = "controller_node";
inline constexpr std::string_view recorder = "recorder_node";
}  // namespace node

namespace topic {
// One topic per entry, fields in TopicInfo order.
// clang-format off
inline constexpr TopicInfo plant_state{
    "rt/fahv/plant/state", "/fahv/plant/state", "fahv_msgs/msg/PlantState",
    "fahv_msgs::msg::dds_::PlantState_", node::plant, QosProfile::lockstep};
inline constexpr TopicInfo reference{
    "rt/fahv/reference", "/fahv/reference", "fahv_msgs/msg/Reference",
    "fahv_msgs::msg::dds_::Reference_", node::reference, QosProfile::lookahead};
inline constexpr TopicInfo control{
    "rt/fahv/control", "/fahv/control", "fahv_msgs/msg/Control",
    "fahv_msgs::msg::dds_::Control_", node::controller, QosProfile::lockstep};
inline constexpr TopicInfo clock{
    "rt/clock", "/clock", "rosgraph_msgs/msg/Clock",
    "rosgraph_msgs::msg::dds_::Clock_", node::plant, QosProfile::lockstep};

inline constexpr std::array<TopicInfo, 4> all{plant_state, reference, control, clock};

// Batch feeds: the samples of state, reference, control, up to 64 per message,
// for the recorder (the reference feed also carries the look-ahead window to
// the plant and the controller). "_batch" is a hidden name token for ros2
// topic list.
inline constexpr TopicInfo plant_state_batch{
    "rt/fahv/_batch/plant/state", "/fahv/_batch/plant/state", "fahv_msgs/msg/PlantStateBatch",
    "fahv_msgs::msg::dds_::PlantStateBatch_", node::plant, QosProfile::batch};
inline constexpr TopicInfo control_batch{
    "rt/fahv/_batch/control", "/fahv/_batch/control", "fahv_msgs/msg/ControlBatch",
    "fahv_msgs::msg::dds_::ControlBatch_", node::controller, QosProfile::batch};
inline constexpr TopicInfo reference_batch{
    "rt/fahv/_batch/reference", "/fahv/_batch/reference", "fahv_msgs/msg/ReferenceBatch",
    "fahv_msgs::msg::dds_::ReferenceBatch_", node::reference, QosProfile::batch};

// Monitor topics: every sample of simulated time k * kMonitorPeriodS of state,
// reference and control (lockstep/observation_writer.hpp), in bursts of at
// most 2 at least 5 ms apart, so that a reader with the ROS 2 default QoS
// (reliable, keep last 10) gets each one. Same types and QoS as the per-step
// topics.
inline constexpr TopicInfo plant_state_monitor{
    "rt/fahv/monitor/plant/state", "/fahv/monitor/plant/state", "fahv_msgs/msg/PlantState",
    "fahv_msgs::msg::dds_::PlantState_", node::plant, QosProfile::lookahead};
inline constexpr TopicInfo reference_monitor{
    "rt/fahv/monitor/reference", "/fahv/monitor/reference", "fahv_msgs/msg/Reference",
    "fahv_msgs::msg::dds_::Reference_", node::reference, QosProfile::lookahead};
inline constexpr TopicInfo control_monitor{
    "rt/fahv/monitor/control", "/fahv/monitor/control", "fahv_msgs/msg/Control",
    "fahv_msgs::msg::dds_::Control_", node::controller, QosProfile::lookahead};
// clang-format on
/// Each per-step topic and its monitor topic.
struct MonitorFeed {
  TopicInfo per_step;
  TopicInfo monitor;
};
inline constexpr std::array<MonitorFeed, 3> monitor_feeds{{{plant_state, plant_state_monitor},
                                                           {reference, reference_monitor},
                                                           {control, control_monitor}}};
/// The monitor topic of a per-step topic, if it has one.
constexpr std::optional<TopicInfo> monitor_of(std::string_view per_step_dds_name) {
  for (const MonitorFeed& f : monitor_feeds) {
    if (f.per_step.dds_name == per_step_dds_name) return f.monitor;
  }
  return std::nullopt;
}
/// Each batch feed, the per-step topic whose samples it carries, and the node
/// that may also write it: the publisher's lockstep peer, which re-sends what
/// a lost publisher had not sent (node/rescue_feed.hpp); empty: nobody.
struct BatchFeed {
  TopicInfo batch;
  TopicInfo per_step;
  std::string_view rescuer;
};
inline constexpr std::array<BatchFeed, 3> batch_feeds{
    {{plant_state_batch, plant_state, node::controller},
     {reference_batch, reference, {}},
     {control_batch, control, node::plant}}};
/// The rescuer of a batch feed (BatchFeed::rescuer), empty for any other topic.
constexpr std::string_view rescuer_of(std::string_view batch_dds_name) {
  for (const BatchFeed& f : batch_feeds) {
    if (f.batch.dds_name == batch_dds_name) return f.rescuer;
  }
  return {};
}
/// The batch feed of a per-step topic, if it has one.
constexpr std::optional<TopicInfo> batch_feed_of(const TopicInfo& per_step) {
  for (const BatchFeed& f : batch_feeds) {
    if (f.per_step.dds_name == per_step.dds_name) return f.batch;
  }
  return std::nullopt;
}
}  // namespace topic

// Looks a topic up by its DDS or its ROS name.
constexpr std::optional<TopicInfo> find_topic(std::string_view name) {
  for (const TopicInfo& t : topic::all) {
    if (t.dds_name == name || t.ros_name == name) return t;
  }
  for (const topic::BatchFeed& f : topic::batch_feeds) {
    if (f.batch.dds_name == name || f.batch.ros_name == name) return f.batch;
  }
  return std::nullopt;
}

// Whether `dds_name` is one of a flight's own observable topics: the per-step
// topics and /clock, their batch feeds and their monitor topics. These are the
// names --namespaced moves under the flight's ROS 2 namespace (participant.hpp);
// lockstep-lane names and other programs' topics are not.
constexpr bool is_flight_topic(std::string_view dds_name) {
  if (const auto t = find_topic(dds_name); t && t->dds_name == dds_name) return true;
  for (const topic::MonitorFeed& f : topic::monitor_feeds) {
    if (f.monitor.dds_name == dds_name) return true;
  }
  return false;
}

// The DDS name of `dds_name` in the ROS 2 namespace /fahv/<flight_id>:
// "rt/fahv/X" -> "rt/fahv/<flight_id>/X", "rt/clock" -> "rt/fahv/<flight_id>/clock"
// for a flight topic (is_flight_topic); any other name unchanged.
inline std::string namespaced_topic_name(std::string_view dds_name, std::string_view flight_id) {
  constexpr std::string_view kRoot = "rt/fahv";
  if (!is_flight_topic(dds_name)) return std::string(dds_name);
  if (dds_name == topic::clock.dds_name)
    return std::string(kRoot) + "/" + std::string(flight_id) + "/clock";
  return std::string(kRoot) + "/" + std::string(flight_id) +
         std::string(dds_name.substr(kRoot.size()));
}

// The DDS name of a topic given by its ROS name ("/fahv/x" or "fahv/x" ->
// "rt/fahv/x", ROS 2's "rt" prefix for topics); a DDS name is returned
// unchanged. For any topic, not only those of the table above.
inline std::string dds_name_of(std::string_view name) {
  if (name.starts_with("rt/")) return std::string(name);
  if (name.starts_with('/')) return "rt" + std::string(name);
  return "rt/" + std::string(name);
}

// The ROS name of a DDS topic name ("rt/fahv/x" -> "/fahv/x"); a name without
// the "rt/" prefix is returned unchanged.
inline std::string ros_name_of(std::string_view dds_name) {
  if (dds_name.starts_with("rt/")) return std::string(dds_name.substr(2));
  return std::string(dds_name);
}

}  // namespace fahv::transport
