#include "fahv/transport/participant.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "builtin_interfaces/msg/TimePubSubTypes.h"
#include "fahv/transport/messages.hpp"
#include "fahv/transport/qos.hpp"
#include "fahv/transport/ros_graph.hpp"
#include "fahv_msgs/msg/ControlPubSubTypes.h"
#include "fahv_msgs/msg/PlantStatePubSubTypes.h"
#include "fahv_msgs/msg/ReferencePubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"

namespace fahv::transport {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::string_view to_string(PeerEvent::Kind kind) {
  switch (kind) {
    case PeerEvent::Kind::discovered:
      return "discovered";
    case PeerEvent::Kind::removed:
      return "removed";
    case PeerEvent::Kind::dropped:
      return "dropped";
  }
  return "unknown";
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

}  // namespace

class ParticipantCore::Listener : public dds::DomainParticipantListener {
 public:
  explicit Listener(ParticipantCore& core) : core_(core) {}

  void on_participant_discovery(dds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    const rtps::GuidPrefix_t& prefix = info.info.m_guid.guidPrefix;
    std::string name = info.info.m_participantName.to_string();
    switch (info.status) {
      case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
        core_.on_peer(PeerEvent::Kind::discovered, prefix, std::move(name));
        break;
      case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
        core_.on_peer(PeerEvent::Kind::removed, prefix, std::move(name));
        break;
      case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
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
      listener_(std::make_unique<Listener>(*this)) {
  if (options.announcement_period >= options.lease) {
    throw std::invalid_argument(
        "fahv::transport: " + where(name_, domain_id_) +
        ": the announcement period must be shorter than the participant lease.");
  }
  dds::DomainParticipantQos pq = dds::PARTICIPANT_QOS_DEFAULT;
  pq.name(name_);
  // ROS 2 reads a participant's security enclave from its user data (ros_graph.hpp).
  const std::string enclave = kRosEnclaveUserData;
  pq.user_data().data_vec(
      std::vector<eprosima::fastrtps::rtps::octet>(enclave.begin(), enclave.end()));
  auto& discovery = pq.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = to_duration(options.lease);
  discovery.leaseDuration_announcementperiod = to_duration(options.announcement_period);
  // UDPv4 only. Fast DDS's shared-memory transport runs a port health check
  // (up to 1 s) when it sends to a process that died, which stalled a peer's
  // publish and its announcements after a kill -9 (so a live node looked
  // dropped); on loopback UDP is as fast here and sends never block on a dead
  // reader. It also leaves no /dev/shm segments behind a crashed node.
  pq.transport().use_builtin_transports = false;
  pq.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());

  // Only on_participant_discovery (not governed by the mask) is wanted here;
  // endpoints have their own listeners.
  participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<dds::DomainId_t>(domain_id_), pq, listener_.get(), dds::StatusMask::none());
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
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT, nullptr);
    if (publisher_ == nullptr) {
      throw std::runtime_error("fahv::transport: could not create the DDS publisher of " +
                               where(name_, domain_id_) + ".");
    }
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT, nullptr);
    if (subscriber_ == nullptr) {
      throw std::runtime_error("fahv::transport: could not create the DDS subscriber of " +
                               where(name_, domain_id_) + ".");
    }
    dds::PublisherQos lockstep_pub = dds::PUBLISHER_QOS_DEFAULT;
    lockstep_pub.partition().push_back(std::string(kLockstepPartition).c_str());
    dds::SubscriberQos lockstep_sub = dds::SUBSCRIBER_QOS_DEFAULT;
    lockstep_sub.partition().push_back(std::string(kLockstepPartition).c_str());
    lockstep_publisher_ = participant_->create_publisher(lockstep_pub, nullptr);
    lockstep_subscriber_ = participant_->create_subscriber(lockstep_sub, nullptr);
    if (lockstep_publisher_ == nullptr || lockstep_subscriber_ == nullptr) {
      throw std::runtime_error(
          "fahv::transport: could not create the lockstep-lane publisher or subscriber of " +
          where(name_, domain_id_) + ".");
    }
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
  participant_->delete_contained_entities();  // anything left, e.g. after a failed delete
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic& ParticipantCore::topic(std::string_view dds_name, std::string_view type_name,
                                   QosProfile profile) {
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

Participant::Participant(int domain_id, std::string node_name, ParticipantOptions options)
    : core_(std::make_shared<detail::ParticipantCore>(domain_id, std::move(node_name), options)) {}

}  // namespace fahv::transport
