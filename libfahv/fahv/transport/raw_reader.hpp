#pragma once
// Raw-bytes subscriptions for the recorder: a RawReader subscribes to any DDS
// topic under any type name and hands every sample's serialized CDR bytes, as
// received (4-byte encapsulation header included), to a callback. No type
// knowledge is needed: the registered TopicDataType's deserialize() copies the
// SerializedPayload.
//
// For a fahvsim topic the raw type replaces the participant's generated type of
// the same name (registered by Participant) and keeps its maximum size, so the
// reader stays bounded and data-sharing works as for the typed readers.
//
// WriterDiscovery reports the topic and type names (and reliability) of every
// remote writer the participant discovers (DomainParticipantListener::
// on_publisher_discovery), so a topic can be recorded without knowing its type.
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "fahv/transport/participant.hpp"
#include "fahv/transport/topics.hpp"

namespace eprosima::fastdds::dds {
class DataReader;
class Subscriber;
class DomainParticipantListener;
}  // namespace eprosima::fastdds::dds

namespace fahv::transport {

// A DDS GUID (12-byte participant prefix, 4-byte entity id), as bytes.
using Guid = std::array<std::uint8_t, 16>;
// "01.0f.xx....|0.0.1.3" (Fast DDS's text of a GUID)
std::string guid_text(const Guid& guid);
// "01.0f.xx...." (the participant's prefix, as PeerEvent::guid_prefix)
std::string guid_prefix_text(const Guid& guid);

struct RawSample {
  std::vector<std::byte> data;           // serialized CDR, encapsulation header included
  std::int64_t source_timestamp_ns = 0;  // writer's clock (DDS source timestamp)
  std::int64_t reception_ns = 0;         // local system clock when taken
  Guid writer{};                         // the writer that sent it (SampleInfo)
};

struct RawReaderOptions {
  std::string dds_topic;                      // "rt/fahv/plant/state"
  std::string type_name;                      // DDS type name, "fahv_msgs::msg::dds_::PlantState_"
  QosProfile profile = QosProfile::lockstep;  // lockstep / lookahead: reliable; best_effort
  // Reader history KEEP_ALL (bounded by the profile's resource limits) even for
  // the clock profile, so a burst is not collapsed to its last sample.
  bool keep_all = true;
};

class RawReader {
 public:
  // `on_sample` runs on a Fast DDS thread for every valid sample: keep it short
  // (the recorder only pushes to a queue). Throws std::runtime_error naming the
  // topic and type on failure.
  RawReader(Participant& participant, RawReaderOptions options,
            std::function<void(RawSample&&)> on_sample);
  ~RawReader();
  RawReader(const RawReader&) = delete;
  RawReader& operator=(const RawReader&) = delete;

  const RawReaderOptions& options() const { return options_; }
  // Currently matched remote writers, and how many were ever matched.
  std::size_t matched_count() const;
  std::size_t total_matched() const;
  // The writers matched since the last call, in match order (each one once;
  // a writer's match is reported before any of its samples).
  std::vector<Guid> take_new_matches();

 private:
  class Listener;
  eprosima::fastdds::dds::Subscriber& subscriber() const;
  std::shared_ptr<detail::ParticipantCore> participant_;
  RawReaderOptions options_;
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

struct DiscoveredWriter {
  std::string dds_topic;
  std::string type_name;
  bool reliable = true;
  std::vector<std::string> partitions;  // its publisher's PARTITION QoS
};

// Who a remote writer is: what discovery said of it and of its participant.
struct WriterSource {
  Guid guid{};
  std::optional<DiscoveredWriter> writer;   // nothing: its discovery was not seen
  std::optional<PeerIdentity> participant;  // nothing: its participant is unknown
  bool trusted = false;                     // authenticated (DDS-Security) or not secure
};

// While alive, wraps the participant's listener (participant discovery keeps
// going to the Participant) and records every discovered remote writer.
class WriterDiscovery {
 public:
  explicit WriterDiscovery(Participant& participant);
  ~WriterDiscovery();
  WriterDiscovery(const WriterDiscovery&) = delete;
  WriterDiscovery& operator=(const WriterDiscovery&) = delete;

  // The first discovered writer of `dds_topic`, if any.
  std::optional<DiscoveredWriter> find(const std::string& dds_topic) const;
  // What is known of writer `guid` (discovered since this object exists).
  WriterSource source(const Guid& guid) const;

 private:
  class Listener;
  std::shared_ptr<detail::ParticipantCore> participant_;
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DomainParticipantListener* previous_ = nullptr;
};

// "pkg::msg::dds_::Type_" -> "pkg/msg/Type"; other names are returned unchanged.
std::string ros_type_from_dds(const std::string& dds_type);
// "pkg/msg/Type" -> "pkg::msg::dds_::Type_"; a name with "::" is returned unchanged.
std::string dds_type_from_ros(const std::string& ros_type);

}  // namespace fahv::transport
