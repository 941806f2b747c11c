#include "fahv/transport/raw_reader.hpp"

#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "builtin_interfaces/msg/TimePubSubTypes.h"
#include "fahv/transport/messages.hpp"
#include "fahv/transport/qos.hpp"
#include "fahv_msgs/msg/ControlPubSubTypes.h"
#include "fahv_msgs/msg/PlantStatePubSubTypes.h"
#include "fahv_msgs/msg/ReferencePubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"

namespace fahv::transport {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// Unbounded (unknown) types: the initial payload size; payloads grow on demand.
constexpr std::uint32_t kUnknownTypeInitialSize = 64 * 1024;

// A TopicDataType that keeps samples as their serialized bytes.
class RawType final : public dds::TopicDataType {
 public:
  RawType(const std::string& name, std::uint32_t max_size, bool bounded) : bounded_(bounded) {
    setName(name.c_str());
    m_typeSize = max_size;
    m_isGetKeyDefined = false;
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }

  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto& s = *static_cast<const RawSample*>(data);
    if (s.data.size() < 4 || s.data.size() > payload->max_size) return false;
    std::memcpy(payload->data, s.data.data(), s.data.size());
    payload->length = static_cast<std::uint32_t>(s.data.size());
    payload->encapsulation = (static_cast<unsigned>(s.data[1]) & 1U) != 0 ? CDR_LE : CDR_BE;
    return true;
  }
  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    auto& s = *static_cast<RawSample*>(data);
    const auto* p = reinterpret_cast<const std::byte*>(payload->data);
    s.data.assign(p, p + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] {
      return static_cast<std::uint32_t>(static_cast<const RawSample*>(data)->data.size());
    };
  }
  void* createData() override { return new RawSample(); }
  void deleteData(void* data) override { delete static_cast<RawSample*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
  bool is_bounded() const override { return bounded_; }

 private:
  bool bounded_;
};

// Maximum serialized size of the fahvsim types (from the generated code).
std::optional<std::uint32_t> known_max_size(const std::string& type_name) {
  const std::vector<dds::TypeSupport> types = fahvsim_type_supports();
  for (const auto& t : types) {
    if (t.get_type_name() == type_name) return t->m_typeSize;
  }
  return std::nullopt;
}

std::int64_t to_ns(const rtps::Time_t& t) {
  return static_cast<std::int64_t>(t.seconds()) * 1000000000LL +
         static_cast<std::int64_t>(t.nanosec());
}

Guid to_guid(const rtps::GUID_t& g) {
  Guid out{};
  for (std::size_t i = 0; i < 12; ++i) out[i] = g.guidPrefix.value[i];
  for (std::size_t i = 0; i < 4; ++i) out[12 + i] = g.entityId.value[i];
  return out;
}

rtps::GUID_t from_guid(const Guid& g) {
  rtps::GUID_t out;
  for (std::size_t i = 0; i < 12; ++i) out.guidPrefix.value[i] = g[i];
  for (std::size_t i = 0; i < 4; ++i) out.entityId.value[i] = g[12 + i];
  return out;
}

std::string where(const detail::ParticipantCore& p, const RawReaderOptions& o) {
  return p.name() + " (DDS domain " + std::to_string(p.domain_id()) + ") topic " + o.dds_topic +
         " (type " + o.type_name + ")";
}

}  // namespace

// ---- RawReader ---------------------------------------------------------------

class RawReader::Listener final : public dds::DataReaderListener {
 public:
  Listener(std::string what, std::function<void(RawSample&&)> on_sample)
      : what_(std::move(what)), on_sample_(std::move(on_sample)) {}

  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    while (reader->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      scratch_.source_timestamp_ns = to_ns(info.source_timestamp);
      scratch_.writer = to_guid(info.sample_identity.writer_guid());
      scratch_.reception_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::system_clock::now().time_since_epoch())
                                  .count();
      on_sample_(std::move(scratch_));
      scratch_ = RawSample{};
    }
  }
  void on_subscription_matched(dds::DataReader*,
                               const dds::SubscriptionMatchedStatus& status) override {
    std::lock_guard lock(mutex_);
    current_ = static_cast<std::size_t>(status.current_count);
    total_ = static_cast<std::size_t>(status.total_count);
    if (status.current_count_change > 0)
      new_matches_.push_back(to_guid(rtps::iHandle2GUID(status.last_publication_handle)));
  }
  void on_requested_incompatible_qos(dds::DataReader*,
                                     const dds::RequestedIncompatibleQosStatus& status) override {
    std::fprintf(stderr,
                 "fahv::transport: %s: a writer offers a QoS incompatible with this reader's "
                 "(policy id %u).\n",
                 what_.c_str(), static_cast<unsigned>(status.last_policy_id));
  }
  void on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& status) override {
    std::fprintf(stderr, "fahv::transport: %s: lost %d sample(s) (total %d).\n", what_.c_str(),
                 status.total_count_change, status.total_count);
  }

  std::size_t current() const {
    std::lock_guard lock(mutex_);
    return current_;
  }
  std::size_t total() const {
    std::lock_guard lock(mutex_);
    return total_;
  }
  std::vector<Guid> take_new_matches() {
    std::lock_guard lock(mutex_);
    return std::exchange(new_matches_, {});
  }

 private:
  std::string what_;
  std::function<void(RawSample&&)> on_sample_;
  RawSample scratch_;  // listener thread only
  mutable std::mutex mutex_;
  std::size_t current_ = 0;
  std::size_t total_ = 0;
  std::vector<Guid> new_matches_;
};

RawReader::RawReader(Participant& participant, RawReaderOptions options,
                     std::function<void(RawSample&&)> on_sample)
    : participant_(participant.core()), options_(std::move(options)) {
  const std::string what = where(*participant_, options_);
  listener_ = std::make_unique<Listener>(what, std::move(on_sample));
  dds::DomainParticipant& dp = participant_->participant();

  // Replace whatever type of that name is registered by the raw type. This
  // fails if a topic of this participant already uses the type.
  const std::optional<std::uint32_t> max_size = known_max_size(options_.type_name);
  if (!dp.find_type(options_.type_name).empty()) {
    if (dp.find_type(options_.type_name)->getName() == options_.type_name &&
        dynamic_cast<RawType*>(dp.find_type(options_.type_name).get()) == nullptr) {
      if (dp.unregister_type(options_.type_name) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error(
            "fahv::transport: " + what +
            ": could not replace the registered type by the raw-bytes type (the type is in use "
            "by another endpoint of this participant).");
      }
    }
  }
  if (dp.find_type(options_.type_name).empty()) {
    dds::TypeSupport raw(new RawType(options_.type_name, max_size.value_or(kUnknownTypeInitialSize),
                                     max_size.has_value()));
    if (raw.register_type(&dp) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("fahv::transport: " + what +
                               ": could not register the raw-bytes type.");
    }
  }

  dds::Topic& topic = participant_->topic(options_.dds_topic, options_.type_name, options_.profile);
  dds::DataReaderQos q = reader_qos(options_.profile, options_.type_name);
  if (options_.keep_all) q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  if (!max_size) {
    // Unbounded: no data-sharing, payloads that grow as needed.
    q.data_sharing().off();
    q.endpoint().history_memory_policy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  }
  const dds::StatusMask mask = dds::StatusMask::data_available()
                               << dds::StatusMask::subscription_matched()
                               << dds::StatusMask::requested_incompatible_qos()
                               << dds::StatusMask::sample_lost();
  reader_ = subscriber().create_datareader(&topic, q, listener_.get(), mask);
  if (reader_ == nullptr) {
    throw std::runtime_error(
        "fahv::transport: " + what + ": could not create the raw reader (QoS profile " +
        std::string(to_string(options_.profile)) + "): Fast DDS rejected the QoS or the topic.");
  }
}

RawReader::~RawReader() {
  reader_->set_listener(nullptr);
  subscriber().delete_datareader(reader_);
}

// A fahvsim topic is read in the flight's partition; any other topic (a ROS 2
// publisher's) in the default partition.
dds::Subscriber& RawReader::subscriber() const {
  return find_topic(options_.dds_topic) ? participant_->subscriber()
                                        : participant_->open_subscriber();
}

std::size_t RawReader::matched_count() const {
  return listener_->current();
}
std::size_t RawReader::total_matched() const {
  return listener_->total();
}
std::vector<Guid> RawReader::take_new_matches() {
  return listener_->take_new_matches();
}

// ---- WriterDiscovery -----------------------------------------------------------

class WriterDiscovery::Listener final : public dds::DomainParticipantListener {
 public:
  explicit Listener(dds::DomainParticipantListener* previous) : previous_(previous) {}

  void on_participant_discovery(dds::DomainParticipant* p,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    if (previous_ != nullptr) previous_->on_participant_discovery(p, std::move(info));
  }
  // DDS-Security's verdicts go on to the Participant too (who is trusted).
  void onParticipantAuthentication(dds::DomainParticipant* p,
                                   rtps::ParticipantAuthenticationInfo&& info) override {
    if (previous_ != nullptr) previous_->onParticipantAuthentication(p, std::move(info));
  }
  // Called before the writer is matched with any local reader (PDP adds the
  // writer's proxy, then EDP pairs it), so a match always finds it here.
  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    DiscoveredWriter w{info.info.topicName().to_string(), info.info.typeName().to_string(),
                       info.info.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS,
                       info.info.m_qos.m_partition.getNames()};
    std::lock_guard lock(mutex_);
    by_guid_.insert_or_assign(to_guid(info.info.guid()), w);
    writers_.emplace(w.dds_topic, std::move(w));  // the first one wins
  }

  std::optional<DiscoveredWriter> find(const std::string& topic) const {
    std::lock_guard lock(mutex_);
    if (auto it = writers_.find(topic); it != writers_.end()) return it->second;
    return std::nullopt;
  }
  std::optional<DiscoveredWriter> find(const Guid& guid) const {
    std::lock_guard lock(mutex_);
    if (auto it = by_guid_.find(guid); it != by_guid_.end()) return it->second;
    return std::nullopt;
  }

 private:
  dds::DomainParticipantListener* previous_;
  mutable std::mutex mutex_;
  std::map<std::string, DiscoveredWriter> writers_;
  std::map<Guid, DiscoveredWriter> by_guid_;
};

WriterDiscovery::WriterDiscovery(Participant& participant) : participant_(participant.core()) {
  dds::DomainParticipant& dp = participant_->participant();
  previous_ = const_cast<dds::DomainParticipantListener*>(dp.get_listener());
  listener_ = std::make_unique<Listener>(previous_);
  // Keep the mask the Participant uses (none): discovery callbacks are not
  // masked, and a data_on_readers bit would divert every reader's data.
  if (dp.set_listener(listener_.get(), dds::StatusMask::none()) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("fahv::transport: " + participant_->name() +
                             ": could not install the writer discovery listener.");
  }
}

WriterDiscovery::~WriterDiscovery() {
  participant_->participant().set_listener(previous_, dds::StatusMask::none());
}

std::optional<DiscoveredWriter> WriterDiscovery::find(const std::string& dds_topic) const {
  return listener_->find(dds_topic);
}

WriterSource WriterDiscovery::source(const Guid& guid) const {
  WriterSource out;
  out.guid = guid;
  out.writer = listener_->find(guid);
  if (auto p = participant_->known_participant(from_guid(guid).guidPrefix)) {
    out.participant = std::move(p->identity);
    out.trusted = p->trusted;
  }
  return out;
}

std::string guid_text(const Guid& guid) {
  std::ostringstream o;
  o << from_guid(guid);
  return o.str();
}

std::string guid_prefix_text(const Guid& guid) {
  std::ostringstream o;
  o << from_guid(guid).guidPrefix;
  return o.str();
}

// ---- names ---------------------------------------------------------------------

std::string ros_type_from_dds(const std::string& dds_type) {
  // pkg::msg::dds_::Type_
  const std::string marker = "::dds_::";
  const auto m = dds_type.find(marker);
  if (m == std::string::npos || dds_type.empty() || dds_type.back() != '_') return dds_type;
  std::string prefix = dds_type.substr(0, m);  // pkg::msg
  std::string name = dds_type.substr(m + marker.size());
  name.pop_back();
  std::string out;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (prefix.compare(i, 2, "::") == 0) {
      out += '/';
      ++i;
    } else {
      out += prefix[i];
    }
  }
  return out + "/" + name;
}

std::string dds_type_from_ros(const std::string& ros_type) {
  if (ros_type.find("::") != std::string::npos) return ros_type;
  const auto last = ros_type.rfind('/');
  if (last == std::string::npos) return ros_type;
  std::string prefix = ros_type.substr(0, last);
  std::string out;
  for (char c : prefix) {
    if (c == '/')
      out += "::";
    else
      out += c;
  }
  return out + "::dds_::" + ros_type.substr(last + 1) + "_";
}

}  // namespace fahv::transport
