#include "fahv/transport/endpoint.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace fahv::transport {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace detail {

void MatchSet::update(const rtps::GUID_t& remote, int current_count_change) {
  std::lock_guard lock(mutex_);
  if (current_count_change > 0) {
    remotes_.insert(remote);
    if (std::find(first_seen_.begin(), first_seen_.end(), remote.guidPrefix) == first_seen_.end())
      first_seen_.push_back(remote.guidPrefix);
  } else if (current_count_change < 0) {
    remotes_.erase(remote);
  }
}

std::vector<rtps::GUID_t> MatchSet::remotes() const {
  std::lock_guard lock(mutex_);
  return {remotes_.begin(), remotes_.end()};
}

std::vector<rtps::GuidPrefix_t> MatchSet::participants_by_age() const {
  std::lock_guard lock(mutex_);
  std::vector<rtps::GuidPrefix_t> out;
  for (const auto& p : first_seen_) {
    if (std::any_of(remotes_.begin(), remotes_.end(),
                    [&](const rtps::GUID_t& g) { return g.guidPrefix == p; }))
      out.push_back(p);
  }
  return out;
}

std::size_t MatchSet::count() const {
  std::lock_guard lock(mutex_);
  return remotes_.size();
}

std::vector<rtps::GuidPrefix_t> MatchSet::participants() const {
  std::lock_guard lock(mutex_);
  std::vector<rtps::GuidPrefix_t> out;
  for (const auto& guid : remotes_) out.push_back(guid.guidPrefix);
  return out;
}

EndpointCore::EndpointCore(std::shared_ptr<ParticipantCore> participant, std::string topic_name,
                           bool is_reader, bool exclusive)
    : participant_(std::move(participant)),
      topic_name_(std::move(topic_name)),
      is_reader_(is_reader),
      exclusive_(exclusive) {}

void EndpointCore::on_match(const rtps::GUID_t& remote, int current_count_change) {
  matches_.update(remote, current_count_change);
  if (!exclusive_ || current_count_change <= 0) return;
  // The participant matched first is the flight's; the newest is the intruder.
  const auto by_age = matches_.participants_by_age();
  if (by_age.size() < 2) return;
  participant_->report_intruder(
      "intruder: a second " +
      std::string(is_reader_ ? "publisher of " : "subscriber on the lockstep lane of ") +
      participant_->flight_topic_name(topic_of_lane_name(topic_name_)) + " in flight " +
      participant_->flight_id() + ": " + participant_->describe_peer(by_age.back()) +
      "; the flight's " + (is_reader_ ? "publisher" : "subscriber") + " is " +
      participant_->describe_peer(by_age.front()) + "; stopping the flight");
}

std::vector<std::string> EndpointCore::matched_peers() const {
  std::set<std::string> names;
  for (const auto& prefix : matches_.participants()) names.insert(participant_->peer_name(prefix));
  return {names.begin(), names.end()};
}

namespace {
std::array<std::uint8_t, 4> entity_of(const rtps::GUID_t& g) {
  std::array<std::uint8_t, 4> e{};
  std::copy_n(g.entityId.value, 4, e.begin());
  return e;
}

ReaderGuid reader_guid_of(const rtps::GUID_t& g) {
  ReaderGuid r{};
  std::copy_n(g.guidPrefix.value, 12, r.begin());
  std::copy_n(g.entityId.value, 4, r.begin() + 12);
  return r;
}

std::string who(const ParticipantCore& p) {
  return p.name() + " (DDS domain " + std::to_string(p.domain_id()) + ")";
}

// A remote endpoint on `topic` that cannot match this one because of a QoS policy.
void warn_incompatible_qos(const ParticipantCore& p, const std::string& topic, bool local_is_reader,
                           unsigned policy_id) {
  std::fprintf(stderr,
               local_is_reader
                   ? "fahv::transport: %s: a writer of %s offers a QoS incompatible with this "
                     "reader's (policy id %u).\n"
                   : "fahv::transport: %s: a reader of %s requested a QoS incompatible with this "
                     "writer's (policy id %u).\n",
               who(p).c_str(), topic.c_str(), policy_id);
}
}  // namespace

// ---- writer -----------------------------------------------------------------

class WriterCore::Listener : public dds::DataWriterListener {
 public:
  Listener(EndpointCore& endpoint, const ParticipantCore& participant, const std::string& topic)
      : endpoint_(endpoint), participant_(participant), topic_(topic) {}

  void on_publication_matched(dds::DataWriter* writer,
                              const dds::PublicationMatchedStatus& status) override {
    const rtps::GUID_t reader = rtps::iHandle2GUID(status.last_subscription_handle);
    endpoint_.on_match(reader, status.current_count_change);
    if (status.current_count_change > 0)
      participant_.acks().on_match(entity_of(writer->guid()), reader_guid_of(reader));
    else if (status.current_count_change < 0)
      participant_.acks().on_unmatch(entity_of(writer->guid()), reader_guid_of(reader));
  }
  void on_offered_incompatible_qos(dds::DataWriter*,
                                   const dds::OfferedIncompatibleQosStatus& status) override {
    warn_incompatible_qos(participant_, topic_, false, status.last_policy_id);
  }

 private:
  EndpointCore& endpoint_;
  const ParticipantCore& participant_;
  const std::string& topic_;
};

WriterCore::WriterCore(std::shared_ptr<ParticipantCore> participant, std::string_view topic_name,
                       std::string_view type_name, QosProfile profile, Lane lane)
    : EndpointCore(std::move(participant), lane_topic_name(topic_name, lane), false,
                   lane == Lane::lockstep),
      listener_(std::make_unique<Listener>(*this, *participant_, topic_name_)),
      lane_(lane) {
  dds::Topic& topic = participant_->topic(topic_name_, type_name, profile);
  dds::StatusMask mask = dds::StatusMask::publication_matched()
                         << dds::StatusMask::offered_incompatible_qos();
  writer_ = participant_->publisher(lane_).create_datawriter(&topic, writer_qos(profile, type_name),
                                                             listener_.get(), mask);
  if (writer_ == nullptr) {
    throw std::runtime_error(
        "fahv::transport: " + who(*participant_) + " could not create a writer on " + topic_name_ +
        " (type " + std::string(type_name) + ", QoS profile " + std::string(to_string(profile)) +
        "): Fast DDS rejected the QoS or the topic.");
  }
}

WriterCore::~WriterCore() {
  if (tracking_) participant_->acks().untrack(entity_of(writer_->guid()));
  writer_->set_listener(nullptr);
  participant_->publisher(lane_).delete_datawriter(writer_);
}

void WriterCore::write(void* sample) {
  const ReturnCode_t rc = writer_->write(sample, dds::HANDLE_NIL);
  if (rc == ReturnCode_t::RETCODE_OK) {
    written_.fetch_add(1, std::memory_order_release);
    return;
  }
  std::string reason;
  if (rc == ReturnCode_t::RETCODE_TIMEOUT) {
    reason =
        "timed out: a matched reader left every history slot unacknowledged (a reader that does "
        "not keep up)";
  } else if (rc == ReturnCode_t::RETCODE_OUT_OF_RESOURCES) {
    reason = "out of resources (history full)";
  } else {
    reason = "Fast DDS return code " + std::to_string(rc());
  }
  throw std::runtime_error("fahv::transport: " + who(*participant_) + " could not publish on " +
                           topic_name_ + ": " + reason + ".");
}

bool WriterCore::wait_for_acknowledgments(std::chrono::milliseconds timeout) {
  const auto ms = timeout.count();
  const eprosima::fastrtps::Duration_t d(static_cast<int32_t>(ms / 1000),
                                         static_cast<uint32_t>((ms % 1000) * 1000000));
  return writer_->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK;
}

void WriterCore::track_reader_losses() {
  if (tracking_) return;
  tracking_ = true;
  const dds::DataWriterQos q = writer_->get_qos();
  const std::int64_t depth = q.history().kind == dds::KEEP_LAST_HISTORY_QOS
                                 ? q.history().depth
                                 : q.resource_limits().max_samples;
  participant_->acks().track(entity_of(writer_->guid()), &written_, depth);
  // Readers matched before this call (their match event went untracked).
  for (const rtps::GUID_t& g : matches_.remotes())
    participant_->acks().on_match(entity_of(writer_->guid()), reader_guid_of(g));
}

std::vector<ReaderLoss> WriterCore::reader_losses(bool at_end) const {
  if (!tracking_) return {};
  std::vector<ReaderGuid> matched;
  for (const rtps::GUID_t& g : matches_.remotes()) matched.push_back(reader_guid_of(g));
  return participant_->acks().losses(entity_of(writer_->guid()), matched, at_end);
}

}  // namespace detail

std::string describe_reader(const detail::ParticipantCore& participant, const ReaderGuid& reader) {
  rtps::GuidPrefix_t prefix;
  std::copy_n(reader.begin(), 12, prefix.value);
  std::string out = participant.describe_peer(prefix);
  // Fast DDS (vendor 01.0f) GUID prefixes: vendor, host id (2 bytes), the
  // process id's low 16 bits (little endian), ... (Fast DDS 2.9
  // src/cpp/rtps/common/GuidUtils.hpp 98-103).
  if (reader[0] == 0x01 && reader[1] == 0x0f &&
      out.find("not a fahvsim node") != std::string::npos) {
    const unsigned pid16 = unsigned{reader[4]} | unsigned{reader[5]} << 8;
    out += " (Fast DDS process id, low 16 bits: " + std::to_string(pid16) + ")";
  }
  char entity[16];
  std::snprintf(entity, sizeof entity, "%02x.%02x.%02x.%02x", reader[12], reader[13], reader[14],
                reader[15]);
  return out + ", reader " + entity;
}

namespace detail {

// ---- reader -----------------------------------------------------------------

class ReaderCore::Listener : public dds::DataReaderListener {
 public:
  Listener(EndpointCore& endpoint, const ParticipantCore& participant, const std::string& topic,
           std::function<void(dds::DataReader&)> on_data)
      : endpoint_(endpoint),
        participant_(participant),
        topic_(topic),
        on_data_(std::move(on_data)) {}

  void on_data_available(dds::DataReader* reader) override { on_data_(*reader); }
  void on_subscription_matched(dds::DataReader*,
                               const dds::SubscriptionMatchedStatus& status) override {
    endpoint_.on_match(rtps::iHandle2GUID(status.last_publication_handle),
                       status.current_count_change);
  }
  void on_requested_incompatible_qos(dds::DataReader*,
                                     const dds::RequestedIncompatibleQosStatus& status) override {
    warn_incompatible_qos(participant_, topic_, true, status.last_policy_id);
  }
  void on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& status) override {
    std::fprintf(stderr, "fahv::transport: %s lost %d sample(s) on %s (total %d).\n",
                 who(participant_).c_str(), status.total_count_change, topic_.c_str(),
                 status.total_count);
  }

 private:
  EndpointCore& endpoint_;
  const ParticipantCore& participant_;
  const std::string& topic_;
  std::function<void(dds::DataReader&)> on_data_;
};

ReaderCore::ReaderCore(std::shared_ptr<ParticipantCore> participant, std::string_view topic_name,
                       std::string_view type_name, QosProfile profile,
                       std::function<void(dds::DataReader&)> on_data, Lane lane, bool exclusive)
    : EndpointCore(std::move(participant), lane_topic_name(topic_name, lane), true, exclusive),
      listener_(std::make_unique<Listener>(*this, *participant_, topic_name_, std::move(on_data))),
      lane_(lane) {
  dds::Topic& topic = participant_->topic(topic_name_, type_name, profile);
  dds::StatusMask mask = dds::StatusMask::data_available()
                         << dds::StatusMask::subscription_matched()
                         << dds::StatusMask::requested_incompatible_qos()
                         << dds::StatusMask::sample_lost();
  reader_ = participant_->subscriber(lane_).create_datareader(
      &topic, reader_qos(profile, type_name), listener_.get(), mask);
  if (reader_ == nullptr) {
    throw std::runtime_error(
        "fahv::transport: " + who(*participant_) + " could not create a reader on " + topic_name_ +
        " (type " + std::string(type_name) + ", QoS profile " + std::string(to_string(profile)) +
        "): Fast DDS rejected the QoS or the topic.");
  }
}

ReaderCore::~ReaderCore() {
  reader_->set_listener(nullptr);
  participant_->subscriber(lane_).delete_datareader(reader_);
}

}  // namespace detail

// ---- wait_for_peers ---------------------------------------------------------

namespace {

std::string seconds_text(std::chrono::milliseconds d) {
  std::ostringstream o;
  o << static_cast<double>(d.count()) / 1000.0 << " s";
  return o.str();
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// Who of `need` is not matched yet (empty when the need is met).
std::vector<std::string> missing_peers(const PeerNeed& need) {
  const std::vector<std::string> matched = need.endpoint->matched_peers();
  if (need.any_one) {
    if (!matched.empty()) return {};
    const auto& expected = need.endpoint->expected_peers();
    return expected.empty() ? std::vector<std::string>{"unknown"} : expected;
  }
  std::vector<std::string> missing;
  for (const auto& p : need.peers) {
    if (std::find(matched.begin(), matched.end(), p) == matched.end()) missing.push_back(p);
  }
  return missing;
}

}  // namespace

bool wait_for_peers(std::string_view node_name, const std::vector<PeerNeed>& needs,
                    std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    std::string message;
    for (const PeerNeed& need : needs) {
      const std::vector<std::string> missing = missing_peers(need);
      if (missing.empty()) continue;
      message +=
          std::string(message.empty() ? "" : "; ") +
          (need.endpoint->is_reader() ? "no publisher matched on " : "no subscriber matched on ") +
          need.endpoint->dds_topic_name() + " (missing: " + join(missing) + ")";
    }
    if (message.empty()) return true;
    if (app::stop_requested()) return false;
    if (std::chrono::steady_clock::now() >= deadline) {
      throw std::runtime_error(std::string(node_name) + ": peers missing after " +
                               seconds_text(timeout) + ": " + message);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

bool wait_for_peers(std::string_view node_name,
                    std::initializer_list<std::reference_wrapper<const Endpoint>> endpoints,
                    std::chrono::milliseconds timeout) {
  std::vector<PeerNeed> needs;
  for (const Endpoint& e : endpoints) needs.push_back({&e, {}, true});
  return wait_for_peers(node_name, needs, timeout);
}

}  // namespace fahv::transport
