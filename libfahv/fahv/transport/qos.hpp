#pragma once
// Every QoS setting of every fahvsim topic, explicit (Fast DDS defaults differ
// from ROS 2's and between writer and reader).
//
// lockstep (state, control, clock)
//   reliable, volatile, KEEP_ALL bounded by resource limits (max_samples =
//   kLockstepMaxSamples), writer blocks up to kLockstepMaxBlocking when every
//   slot holds an unacknowledged sample. Why KEEP_ALL rather than KEEP_LAST n:
//   a KEEP_LAST writer silently overwrites samples a slow reader (the recorder)
//   has not acknowledged yet; KEEP_ALL turns a lagging reader into back-pressure
//   on the writer (publish() blocks, then fails with a timeout error), so every
//   reader that keeps up gets every sample and a reader that does not is
//   reported instead of losing data. The bound keeps memory preallocated.
//   Acknowledgements come back with the writer's heartbeats (every 20 ms), so
//   the bound must hold more than 20 ms of samples at the fastest loop rate:
//   8192 samples is ~1.6 s at 5000 steps/s (about 1.3 MB per endpoint).
//   /clock is reliable too (rmw_qos_profile_clock is best effort): the
//   reference node paces itself on it, and a lost tick would stall the loop.
//   A reliable writer still matches ROS 2's best-effort /clock subscriptions.
//   Synchronous publish mode: write() hands the sample to the transport in the
//   calling thread, no extra thread wake-up per hop.
// lookahead (the per-step topics as observers get them: reference, and the
// observable copies of state and control)
//   as lockstep, but asynchronous publish mode: a node publishes a burst of
//   samples at once, and Fast DDS's sender thread packs it into few datagrams
//   (one reader wake-up per burst); and the writer keeps only its last
//   kLockstepMaxSamples (KEEP_LAST), so a reader that does not keep up loses
//   its oldest samples instead of holding write() (reader_losses.hpp says who
//   missed what). Readers stay KEEP_ALL.
// batch (the feeds /fahv/_batch/...: up to 64 samples per message, read by the
// recorder; the reference feed also by the plant and the controller)
//   as lookahead (writers keep their last kBatchMaxSamples batches), with a
//   100 ms heartbeat.
// best_effort (topics the recorder records from a best-effort writer)
//   best effort, volatile, keep last 1.
// all
//   deadline and lifespan infinite, liveliness AUTOMATIC with infinite lease
//   (peer loss is detected through the participant lease, participant.hpp),
//   data-sharing OFF (its delivery to volatile readers skips samples written
//   before the reader matched; the RTPS reliability protocol repairs them),
//   PREALLOCATED memory policy.
#include <chrono>
#include <cstdint>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>
#include <string>
#include <string_view>

#include "fahv/transport/topics.hpp"

namespace fahv::transport {

inline constexpr std::int32_t kLockstepMaxSamples = 8192;
// Batch messages hold 64 steps (~8.7 KB each): 256 of them are 16384 steps,
// more back-pressure horizon than kLockstepMaxSamples, in about 2.2 MB of
// preallocated memory per endpoint (8192 batch slots would be 71 MB).
inline constexpr std::int32_t kBatchMaxSamples = 256;
inline constexpr std::chrono::seconds kLockstepMaxBlocking{5};

eprosima::fastdds::dds::TopicQos topic_qos(QosProfile profile);
// With `dds_type` ("fahv_msgs::msg::dds_::PlantState_"), the endpoint's
// USER_DATA carries the type's RIHS01 hash as rmw does (type_hash_user_data).
eprosima::fastdds::dds::DataWriterQos writer_qos(QosProfile profile,
                                                 std::string_view dds_type = {});
eprosima::fastdds::dds::DataReaderQos reader_qos(QosProfile profile,
                                                 std::string_view dds_type = {});

/// "fahv_msgs/msg/PlantState" for the DDS type name "fahv_msgs::msg::dds_::PlantState_".
std::string ros_type_of_dds_type(std::string_view dds_type);
/// The endpoint USER_DATA rmw writes for a type (rmw_dds_common
/// encode_type_hash_for_user_data_qos, used by rmw_fastrtps qos.cpp
/// fill_data_entity_qos_from_profile): "typehash=RIHS01_<64 hex>;", no NUL,
/// the RIHS01 hash computed from the .msg files (fahv/recording/type_hash.hpp);
/// "" for a type that has no .msg file there (as rmw, which then sends none).
std::string type_hash_user_data(std::string_view dds_type);

// One line per setting, for the README table and log output.
std::string describe_qos(QosProfile profile);

// The writer QoS as rosbag2 records it in `offered_qos_profiles` (MCAP channel
// metadata): the YAML of rosbag2 bag metadata version 9 (ROS 2 Jazzy), a list
// with one map per publisher; enums as rmw's strings (keep_last, reliable,
// volatile, automatic), infinite durations as RMW_DURATION_INFINITE, i.e. sec
// 9223372036 / nsec 854775807. Integer enums would be misread as UNKNOWN by a
// Jazzy reader of a version-9 bag.
std::string offered_qos_profiles_yaml(QosProfile profile);

// Short name: "lockstep" / "lookahead" / "batch" / "best_effort".
std::string_view to_string(QosProfile profile);

}  // namespace fahv::transport
