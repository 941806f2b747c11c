#include "fahv/transport/participant.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "builtin_interfaces/msg/TimePubSubTypes.h"
#include "fahv/config/name_table.hpp"
#include "fahv/transport/messages.hpp"
#include "fahv/transport/qos.hpp"
#include "fahv/transport/ros_graph.hpp"
#include "fahv/transport/security.hpp"
#include "fahv_msgs/msg/ControlPubSubTypes.h"
#include "fahv_msgs/msg/PlantStatePubSubTypes.h"
#include "fahv_msgs/msg/ReferencePubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"

namespace fahv::transport {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::string_view to_string(PeerEvent::Kind kind) {
  static const config::NameTable<PeerEvent::Kind> table{{"discovered", PeerEvent::Kind::discovered},
                                                        {"removed", PeerEvent::Kind::removed},
                                                        {"dropped", PeerEvent::Kind::dropped}};
  return table.name(kind);
}

namespace detail {
namespace {

std::string prefix_string(const rtps::GuidPrefix_t& prefix) {
  std::ostringstream o;
  o << prefix;
  return o.str();
}

eprosima::fastrtps::Duration_t to_duration(std::chrono::milliseconds d) {
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(d.count() / 1000),
                                        static_cast<std::uint32_t>((d.count() % 1000) * 1000000));
}

std::string where(const std::string& node, int domain) {
  return "node " + node + " (DDS domain " + std::to_string(domain) + ")";
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "?";
  return buf;
}

// What a fahvsim participant says of itself, in the USER_DATA layout rmw
// writes and parses ("key=value;" pairs, alphanumeric keys, a trailing NUL as
// rmw_fastrtps' snprintf leaves it): rmw's own "enclave=/;" first (a ROS 2
// process ignores a participant without an enclave), then fahvsim's fields:
//   enclave=/;fahvsim=1;flight=ID;host=HOST;pid=PID;\0
constexpr std::string_view kUserDataTag = "fahvsim=1;";
std::string user_data_text(const std::string& flight) {
  std::string text = std::string(kRosEnclaveUserData) + std::string(kUserDataTag) +
                     "flight=" + flight + ";host=" + host_name() +
                     ";pid=" + std::to_string(::getpid()) + ";";
  text.push_back('\0');
  return text;
}

template <class Bytes>
PeerIdentity identity_of(std::string name, const Bytes& user_data, std::string prefix) {
  PeerIdentity id;
  id.name = std::move(name);
  id.guid_prefix = std::move(prefix);
  std::string text(user_data.begin(), user_data.end());
  if (const auto nul = text.find('\0'); nul != std::string::npos) text.resize(nul);
  std::map<std::string, std::string> fields;
  std::istringstream in(text);
  for (std::string field; std::getline(in, field, ';');) {
    const auto eq = field.find('=');
    if (eq != std::string::npos) fields[field.substr(0, eq)] = field.substr(eq + 1);
  }
  if (fields["fahvsim"] != "1") return id;  // not a fahvsim participant
  id.flight = fields["flight"];
  if (fields.count("host") > 0) id.host = fields["host"];
  id.pid = std::strtol(fields["pid"].c_str(), nullptr, 10);
  return id;
}

}  // namespace

class ParticipantCore::Listener : public dds::DomainParticipantListener {
 public:
  explicit Listener(ParticipantCore& core) : core_(core) {}

  void onParticipantAuthentication(dds::DomainParticipant*,
                                   rtps::ParticipantAuthenticationInfo&& info) override {
    core_.on_authentication(
        info.guid.guidPrefix,
        info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT);
  }

  void on_participant_discovery(dds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    const rtps::GuidPrefix_t& prefix = info.info.m_guid.guidPrefix;
    PeerIdentity id = identity_of(info.info.m_participantName.to_string(),
                                  info.info.m_userData.data_vec(), prefix_string(prefix));
    std::string name = id.name;
    switch (info.status) {
      case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
        // A peer once it is of this flight (and, when secure, authenticated).
        core_.on_discovered(prefix, std::move(id));
        break;
      case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
        if (core_.is_flight_peer(prefix))
          core_.on_peer(PeerEvent::Kind::removed, prefix, std::move(name));
        break;
      case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
        if (core_.is_flight_peer(prefix))
          core_.on_peer(PeerEvent::Kind::dropped, prefix, std::move(name));
        break;
      default:
        break;
    }
  }

 private:
  ParticipantCore& core_;
};

ParticipantCore::ParticipantCore(int domain_id, std::string node_name,
                                 const ParticipantOptions& options)
    : name_(std::move(node_name)),
      domain_id_(domain_id),
      flight_id_(options.flight_id),
      namespaced_(options.namespaced),
      secure_(!options.security_dir.empty()),
      listener_(std::make_unique<Listener>(*this)) {
  if (options.announcement_period >= options.lease) {
    throw std::invalid_argument(
        "fahv::transport: " + where(name_, domain_id_) +
        ": the announcement period must be shorter than the participant lease.");
  }
  check_flight_id(flight_id_);
  check_network(options.network);
  dds::DomainParticipantQos pq = dds::PARTICIPANT_QOS_DEFAULT;
  pq.name(name_);
  auto& discovery = pq.wire_protocol().builtin.discovery_config;
  // Across hosts a link may lose frames: a lease of kRemoteLease (announcements
  // still every 200 ms) needs 15 announcements lost in a row to drop a live
  // peer; on this host only the short lease stands (a kill -9 is seen in ~1 s).
  const std::chrono::milliseconds lease =
      options.network.local_only() ? options.lease : std::max(options.lease, kRemoteLease);
  discovery.leaseDuration = to_duration(lease);
  discovery.leaseDuration_announcementperiod = to_duration(options.announcement_period);
  apply_network(pq, options.network, domain_id_, acks_);
  if (!options.security_dir.empty()) {
    // Files first: a missing or wrong one is named here, not left to Fast DDS.
    const SecurityFiles files = security_files(options.security_dir, name_);
    check_security_files(files, name_);
    apply_security(pq, files);
  }
  // ROS 2 reads a participant's security enclave from its user data (ros_graph.hpp).
  const std::string ud = user_data_text(flight_id_);
  pq.user_data().setValue(std::vector<eprosima::fastrtps::rtps::octet>(ud.begin(), ud.end()));

  // Only on_participant_discovery (not governed by the mask) is wanted here;
  // endpoints have their own listeners.
  participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<dds::DomainId_t>(domain_id_), pq, listener_.get(), dds::StatusMask::none());
  if (participant_ == nullptr && !options.security_dir.empty()) {
    throw std::runtime_error("fahv::transport: security set-up failed for " +
                             where(name_, domain_id_) + " with the security folder " +
                             security_files(options.security_dir, name_).dir.string() +
                             ": Fast DDS refused the participant (its log lines above say why).");
  }
  if (participant_ == nullptr) {
    throw std::runtime_error("fahv::transport: could not create the DDS participant of " +
                             where(name_, domain_id_) +
                             " (invalid domain id, or no transport available).");
  }
  try {
    const std::vector<dds::TypeSupport> types = fahvsim_type_supports();
    for (const auto& type : types) {
      if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("fahv::transport: could not register type " +
                                 type.get_type_name() + " on " + where(name_, domain_id_) + ".");
      }
    }
    create_lanes();
  } catch (...) {
    participant_->set_listener(nullptr);
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    throw;
  }
}

ParticipantCore::~ParticipantCore() {
  // Endpoints are gone (they hold this core); delete the rest, children first.
  participant_->set_listener(nullptr);
  for (auto& [name, topic] : topics_) participant_->delete_topic(topic);
  topics_.clear();
  participant_->delete_publisher(publisher_);
  participant_->delete_subscriber(subscriber_);
  participant_->delete_publisher(lockstep_publisher_);
  participant_->delete_subscriber(lockstep_subscriber_);
  participant_->delete_subscriber(open_subscriber_);
  participant_->delete_contained_entities();  // anything left, e.g. after a failed delete
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

// The publishers and subscribers of both lanes, in the flight's partitions
// (participant.hpp), and the open subscriber (default partition).
void ParticipantCore::create_lanes() {
  const std::string flight = "fahv." + flight_id_;
  const std::string lockstep = std::string(kLockstepPartition) + "." + flight_id_;
  dds::PublisherQos pub = dds::PUBLISHER_QOS_DEFAULT;
  pub.partition().push_back("");  // the default partition: ROS 2 subscribers
  pub.partition().push_back(flight.c_str());
  dds::SubscriberQos sub = dds::SUBSCRIBER_QOS_DEFAULT;
  sub.partition().push_back(flight.c_str());
  dds::PublisherQos lockstep_pub = dds::PUBLISHER_QOS_DEFAULT;
  lockstep_pub.partition().push_back(lockstep.c_str());
  dds::SubscriberQos lockstep_sub = dds::SUBSCRIBER_QOS_DEFAULT;
  lockstep_sub.partition().push_back(lockstep.c_str());
  publisher_ = participant_->create_publisher(pub, nullptr);
  subscriber_ = participant_->create_subscriber(sub, nullptr);
  lockstep_publisher_ = participant_->create_publisher(lockstep_pub, nullptr);
  lockstep_subscriber_ = participant_->create_subscriber(lockstep_sub, nullptr);
  open_subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT, nullptr);
  if (publisher_ == nullptr || subscriber_ == nullptr || lockstep_publisher_ == nullptr ||
      lockstep_subscriber_ == nullptr || open_subscriber_ == nullptr) {
    throw std::runtime_error(
        "fahv::transport: could not create the DDS publishers and subscribers of " +
        where(name_, domain_id_) + ".");
  }
}

std::string ParticipantCore::flight_topic_name(std::string_view dds_name) const {
  return namespaced_ ? namespaced_topic_name(dds_name, flight_id_) : std::string(dds_name);
}

std::string ParticipantCore::foreign_note(const PeerIdentity& identity) {
  const std::string key =
      identity.flight.empty()
          ? "participant " + identity.name + " " + identity.guid_prefix
          : identity.flight + " " + identity.host + " " + std::to_string(identity.pid);
  if (!foreign_reported_.insert(key).second) return {};
  return identity.flight.empty()
             ? "a participant that is not a fahvsim node (name '" + identity.name +
                   "', GUID prefix " + identity.guid_prefix + ") is on domain " +
                   std::to_string(domain_id_) +
                   "; it may read this flight's observable topics but is never "
                   "taken for a flight peer"
             : "another flight (id " + identity.flight + ", host " + identity.host + ", pid " +
                   std::to_string(identity.pid) + ") is on domain " + std::to_string(domain_id_) +
                   "; this flight is unaffected";
}

void ParticipantCore::on_discovered(const rtps::GuidPrefix_t& prefix, PeerIdentity identity) {
  std::string note, name = identity.name;
  bool announce = false;
  {
    std::lock_guard lock(peers_mutex_);
    // Secure: nothing is said of (or done with) a participant before it has
    // authenticated (on_authentication).
    const bool trusted = !secure_ || authenticated_.count(prefix) > 0;
    if (!same_flight(identity)) {
      if (trusted) note = foreign_note(identity);
    } else if (trusted) {
      announce = peer_announced_.insert(prefix).second;
    }
    identities_[prefix] = std::move(identity);
  }
  if (!note.empty()) std::fprintf(stderr, "%s: %s.\n", name_.c_str(), note.c_str());
  if (announce) on_peer(PeerEvent::Kind::discovered, prefix, std::move(name));
}

void ParticipantCore::on_authentication(const rtps::GuidPrefix_t& prefix, bool authorized) {
  std::string note, name;
  bool announce = false;
  {
    std::lock_guard lock(peers_mutex_);
    const auto it = identities_.find(prefix);
    if (authorized) {
      authenticated_.insert(prefix);
      if (it != identities_.end()) {
        if (same_flight(it->second)) {
          announce = peer_announced_.insert(prefix).second;
          name = it->second.name;
        } else {
          note = foreign_note(it->second);
        }
      }
    } else {
      authenticated_.erase(prefix);
      if (foreign_reported_.insert("unauthenticated " + prefix_string(prefix)).second) {
        note = "a participant that failed DDS-Security authentication (" +
               (it != identities_.end() ? "name '" + it->second.name + "', " : std::string()) +
               "GUID prefix " + prefix_string(prefix) + ") is on domain " +
               std::to_string(domain_id_) +
               "; it receives nothing from this flight and nothing it sends is taken";
      }
    }
  }
  if (!note.empty()) std::fprintf(stderr, "%s: %s.\n", name_.c_str(), note.c_str());
  if (announce) on_peer(PeerEvent::Kind::discovered, prefix, std::move(name));
}

bool ParticipantCore::is_flight_peer(const rtps::GuidPrefix_t& prefix) const {
  std::lock_guard lock(peers_mutex_);
  const auto it = identities_.find(prefix);
  return it != identities_.end() && same_flight(it->second) &&
         (!secure_ || authenticated_.count(prefix) > 0);
}

std::string ParticipantCore::describe_peer(const rtps::GuidPrefix_t& prefix) const {
  std::lock_guard lock(peers_mutex_);
  if (auto it = identities_.find(prefix); it != identities_.end()) return it->second.describe();
  return "<unknown participant " + prefix_string(prefix) + ">";
}

std::optional<ParticipantCore::KnownParticipant> ParticipantCore::known_participant(
    const rtps::GuidPrefix_t& prefix) const {
  std::lock_guard lock(peers_mutex_);
  const auto it = identities_.find(prefix);
  if (it == identities_.end()) return std::nullopt;
  return KnownParticipant{it->second, !secure_ || authenticated_.count(prefix) > 0};
}

void ParticipantCore::report_intruder(const std::string& message) {
  {
    std::lock_guard lock(peers_mutex_);
    if (!intruder_.empty()) return;
    intruder_ = message;
  }
  intruded_.store(true, std::memory_order_relaxed);
}

std::string ParticipantCore::intruder() const {
  std::lock_guard lock(peers_mutex_);
  return intruder_;
}

dds::Topic& ParticipantCore::topic(std::string_view plain_name, std::string_view type_name,
                                   QosProfile profile) {
  const std::string mapped = flight_topic_name(plain_name);
  const std::string_view dds_name = mapped;
  std::lock_guard lock(topics_mutex_);
  if (auto it = topics_.find(dds_name); it != topics_.end()) {
    if (it->second->get_type_name() != type_name) {
      throw std::runtime_error("fahv::transport: " + where(name_, domain_id_) + " uses topic " +
                               std::string(dds_name) + " with type " + std::string(type_name) +
                               ", but it was created with type " + it->second->get_type_name() +
                               ".");
    }
    return *it->second;
  }
  dds::Topic* t =
      participant_->create_topic(std::string(dds_name), std::string(type_name), topic_qos(profile));
  if (t == nullptr) {
    throw std::runtime_error("fahv::transport: " + where(name_, domain_id_) +
                             " could not create topic " + std::string(dds_name) + " of type " +
                             std::string(type_name) +
                             " (type not registered, or inconsistent topic QoS).");
  }
  topics_.emplace(std::string(dds_name), t);
  return *t;
}

std::string ParticipantCore::peer_name(const rtps::GuidPrefix_t& prefix) const {
  std::lock_guard lock(peers_mutex_);
  if (auto it = peers_.find(prefix); it != peers_.end()) return it->second.name;
  // An observer (a ROS 2 tool, a recorder of another vendor) is not a flight
  // peer, but --wait-for names it by its DDS participant name.
  if (auto it = identities_.find(prefix); it != identities_.end()) return it->second.name;
  return "<unknown participant " + prefix_string(prefix) + ">";
}

void ParticipantCore::set_peer_callback(std::function<void(const PeerEvent&)> callback) {
  std::lock_guard lock(peers_mutex_);
  callback_ = std::move(callback);
}

std::vector<std::string> ParticipantCore::known_peers() const {
  std::lock_guard lock(peers_mutex_);
  std::set<std::string> names;
  for (const auto& [prefix, peer] : peers_) {
    if (peer.alive) names.insert(peer.name);
  }
  return {names.begin(), names.end()};
}

std::vector<std::string> ParticipantCore::lost_peers() const {
  std::lock_guard lock(peers_mutex_);
  std::set<std::string> lost, alive;
  for (const auto& [prefix, peer] : peers_) (peer.alive ? alive : lost).insert(peer.name);
  std::vector<std::string> out;
  std::set_difference(lost.begin(), lost.end(), alive.begin(), alive.end(),
                      std::back_inserter(out));
  return out;
}

bool ParticipantCore::wait_peer(std::string_view name, bool lost,
                                std::chrono::steady_clock::time_point deadline) const {
  auto done = [&] {
    bool any_alive = false, any_lost = false;
    for (const auto& [prefix, peer] : peers_) {
      if (peer.name != name) continue;
      (peer.alive ? any_alive : any_lost) = true;
    }
    return lost ? (any_lost && !any_alive) : any_alive;
  };
  std::unique_lock lock(peers_mutex_);
  return peers_cv_.wait_until(lock, deadline, done);
}

void ParticipantCore::on_peer(PeerEvent::Kind kind, const rtps::GuidPrefix_t& prefix,
                              std::string name) {
  std::function<void(const PeerEvent&)> callback;
  PeerEvent event{kind, std::move(name), prefix_string(prefix)};
  const bool discovered = kind == PeerEvent::Kind::discovered;
  {
    std::lock_guard lock(peers_mutex_);
    Peer& peer = peers_[prefix];
    if (discovered) {
      peer.name = event.name;
      peer.alive = true;
    } else {
      peer_announced_.erase(prefix);  // announced again should it come back
      if (event.name.empty()) event.name = peer.name;
      if (peer.name.empty()) peer.name = event.name;
    }
    callback = callback_;
  }
  // A discovery is visible at once (endpoint matches name the peer through
  // it); a loss only after the callback has handled it, so whoever sees the
  // loss (lost_peers, wait_peer) also sees what the callback recorded.
  if (discovered) peers_cv_.notify_all();
  if (callback) callback(event);
  if (!discovered) {
    {
      std::lock_guard lock(peers_mutex_);
      peers_[prefix].alive = false;
    }
    peers_cv_.notify_all();
  }
}

}  // namespace detail

std::string PeerIdentity::describe() const {
  std::string out = name.empty() ? "<unnamed participant>" : name;
  if (flight.empty()) return out + " (not a fahvsim node, GUID prefix " + guid_prefix + ")";
  return out + " (host " + host + ", pid " + std::to_string(pid) + ")";
}

void check_flight_id(const std::string& id) {
  bool ok = !id.empty() && id.size() <= 40 && std::isalpha(static_cast<unsigned char>(id[0]));
  for (char c : id) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) {
    throw std::invalid_argument("flight id '" + id +
                                "': expected 1-40 letters, digits or '_', starting with a letter "
                                "(a ROS 2 name token)");
  }
}

Participant::Participant(int domain_id, std::string node_name, ParticipantOptions options)
    : core_(std::make_shared<detail::ParticipantCore>(domain_id, std::move(node_name), options)) {}

}  // namespace fahv::transport
