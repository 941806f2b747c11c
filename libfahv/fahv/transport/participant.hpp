#pragma once
// RAII DDS participant of one fahvsim node: the participant name is the node
// name, the participant lease is short so that a peer killed with SIGKILL is
// reported lost within ~1-2 s, and a participant listener keeps the map from
// remote participant GUID prefixes to names (used to say which peer is missing).
//
// Endpoints (endpoint.hpp) keep the participant's core alive: the DDS
// participant is deleted after the last of the Participant and its endpoints.
//
// Flights: every participant belongs to one flight (flight id). Its user data
// says "enclave=/;fahvsim=1;flight=ID;host=HOST;pid=PID;" (and a NUL), rmw's
// key=value layout with rmw's own enclave first; its endpoints are in DDS
// partitions that carry the id (the lockstep lane in "fahv_lockstep.ID"; the
// observable lane's readers in "fahv.ID", its writers in "fahv.ID" and the
// default partition, so ROS 2 subscribers still see them), so two flights on
// one domain never match. A participant of another flight (or no fahvsim
// participant at all) is reported once and otherwise ignored: it is never a
// peer. With `namespaced`, the fahvsim topics are /fahv/ID/... instead of
// /fahv/... (one ROS 2 namespace per flight).
//
// Network (network.hpp): this host only by default (UDPv4 on 127.0.0.1, no
// multicast); other hosts through initial peers or a discovery server.
//
// Security (security.hpp): with `security_dir`, DDS-Security's builtin
// plugins authenticate every participant, encrypt discovery and data, and
// enforce each node's permissions; the files are checked first. Fast DDS
// reports every participant it hears of, authenticated or not: a secure
// participant takes a remote one for a peer (and its end for a lost peer)
// only once it has authenticated, and says once of each that failed.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "fahv/transport/ack_ledger.hpp"
#include "fahv/transport/network.hpp"
#include "fahv/transport/topics.hpp"

namespace fahv::transport {

struct PeerEvent {
  enum class Kind {
    discovered,  // a remote participant appeared
    removed,     // it left cleanly (deleted its participant)
    dropped,     // its lease expired: crashed, killed or disconnected
  };
  Kind kind;
  std::string name;         // remote participant name (= node name)
  std::string guid_prefix;  // "01.0f.xx...."
};
std::string_view to_string(PeerEvent::Kind kind);

// Who a remote participant is, from its participant name and user data.
struct PeerIdentity {
  std::string name;              // participant name (= node name)
  std::string flight;            // flight id; empty: not a fahvsim participant
  std::string host = "?";        // host name it announced
  long pid = 0;                  // process id it announced (0: unknown)
  std::string guid_prefix;       // "01.0f.xx...."
  std::string describe() const;  // "controller_node (host h, pid 123)"
};

inline constexpr std::string_view kDefaultFlightId = "default";
// The participant lease when the flight reaches other hosts (network.hpp).
inline constexpr std::chrono::milliseconds kRemoteLease{3000};

struct ParticipantOptions {
  // A remote participant that has not announced itself for `lease` is dropped.
  std::chrono::milliseconds lease{1000};
  std::chrono::milliseconds announcement_period{200};
  // The flight this participant belongs to (letters, digits, '_'; starts with
  // a letter, at most 40 characters: it is a ROS 2 name token).
  std::string flight_id{kDefaultFlightId};
  // Topics /fahv/<flight_id>/... (and /fahv/<flight_id>/clock) instead of /fahv/...
  bool namespaced = false;
  NetworkOptions network;
  // DDS-Security folder (scripts/make_security.sh); empty: no security.
  std::string security_dir;
};

// Checks a flight id; throws std::invalid_argument saying what is expected.
void check_flight_id(const std::string& id);

namespace detail {

// Shared state of a participant; endpoints hold a shared_ptr to it.
class ParticipantCore {
 public:
  ParticipantCore(int domain_id, std::string node_name, const ParticipantOptions& options);
  ~ParticipantCore();
  ParticipantCore(const ParticipantCore&) = delete;
  ParticipantCore& operator=(const ParticipantCore&) = delete;

  const std::string& name() const { return name_; }
  int domain_id() const { return domain_id_; }
  const std::string& flight_id() const { return flight_id_; }
  bool namespaced() const { return namespaced_; }
  // The DDS name this flight uses for `dds_name` (namespaced fahvsim topics).
  std::string flight_topic_name(std::string_view dds_name) const;
  eprosima::fastdds::dds::DomainParticipant& participant() { return *participant_; }
  eprosima::fastdds::dds::Publisher& publisher(Lane lane = Lane::observable) {
    return lane == Lane::lockstep ? *lockstep_publisher_ : *publisher_;
  }
  eprosima::fastdds::dds::Subscriber& subscriber(Lane lane = Lane::observable) {
    return lane == Lane::lockstep ? *lockstep_subscriber_ : *subscriber_;
  }
  // The default partition (no flight): for topics that are not fahvsim's.
  eprosima::fastdds::dds::Subscriber& open_subscriber() { return *open_subscriber_; }

  // The topic `dds_name` with type `type_name` (one of the registered types),
  // created on first use. Throws if the name is used with another type.
  eprosima::fastdds::dds::Topic& topic(std::string_view dds_name, std::string_view type_name,
                                       QosProfile profile);

  // Name of a remote participant, "<unknown participant PREFIX>" if not known.
  std::string peer_name(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;
  // "name (host h, pid p)" of any participant discovered (of this flight or not).
  std::string describe_peer(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;
  // What a discovered participant (of this flight or not) said of itself, and
  // whether it is trusted: authenticated when secure, always otherwise.
  struct KnownParticipant {
    PeerIdentity identity;
    bool trusted = false;
  };
  std::optional<KnownParticipant> known_participant(
      const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;

  // A second publisher of a single-publisher topic (or a second reader on the
  // lockstep lane): printed once; the lockstep loop stops on it (PeerGuard).
  void report_intruder(const std::string& message);
  bool intruded() const { return intruded_.load(std::memory_order_relaxed); }
  std::string intruder() const;

  // Every remote participant seen, this flight or not (the listener calls it).
  void on_discovered(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix, PeerIdentity identity);
  bool same_flight(const PeerIdentity& identity) const { return identity.flight == flight_id_; }
  bool is_flight_peer(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;

  void set_peer_callback(std::function<void(const PeerEvent&)> callback);
  std::vector<std::string> known_peers() const;
  std::vector<std::string> lost_peers() const;
  bool wait_peer(std::string_view name, bool lost,
                 std::chrono::steady_clock::time_point deadline) const;

  void on_peer(PeerEvent::Kind kind, const eprosima::fastrtps::rtps::GuidPrefix_t& prefix,
               std::string name);
  // DDS-Security's verdict on a remote participant (the listener calls it).
  void on_authentication(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix, bool authorized);
  bool secure() const { return secure_; }
  // What remote readers acknowledged of the writers that track it (ack_ledger.hpp).
  AckLedger& acks() const { return *acks_; }

 private:
  class Listener;
  void create_lanes();
  struct Peer {
    std::string name;
    bool alive = true;
  };

  std::string name_;
  int domain_id_;
  std::string flight_id_;
  bool namespaced_;
  bool secure_ = false;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> authenticated_;   // peers_mutex_
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> peer_announced_;  // peers_mutex_
  // The note on a participant of another flight (or none), once per participant.
  std::string foreign_note(const PeerIdentity& identity);  // with peers_mutex_ held
  std::atomic<bool> intruded_{false};
  std::string intruder_;  // guarded by peers_mutex_
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, PeerIdentity> identities_;  // peers_mutex_
  std::set<std::string> foreign_reported_;                                     // peers_mutex_
  mutable std::mutex peers_mutex_;
  mutable std::condition_variable peers_cv_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, Peer> peers_;
  std::function<void(const PeerEvent&)> callback_;

  std::shared_ptr<AckLedger> acks_ = std::make_shared<AckLedger>();  // shared with the transport
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::Publisher* lockstep_publisher_ = nullptr;  // partition kLockstepPartition
  eprosima::fastdds::dds::Subscriber* lockstep_subscriber_ =
      nullptr;                                                     // partition kLockstepPartition
  eprosima::fastdds::dds::Subscriber* open_subscriber_ = nullptr;  // default partition
  std::mutex topics_mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*, std::less<>> topics_;
};

}  // namespace detail

class Participant {
 public:
  // Creates the DDS participant (name = node_name) on `domain_id`, its
  // publisher and subscriber, and registers every fahvsim message type.
  // Throws std::runtime_error naming the node and domain on failure.
  Participant(int domain_id, std::string node_name, ParticipantOptions options = {});
  Participant(Participant&&) noexcept = default;
  Participant& operator=(Participant&&) noexcept = default;
  ~Participant() = default;

  const std::string& name() const { return core_->name(); }
  int domain_id() const { return core_->domain_id(); }
  const std::string& flight_id() const { return core_->flight_id(); }

  // Called from a Fast DDS thread on every discovered / removed / dropped
  // remote participant: keep it short and thread-safe.
  void set_peer_callback(std::function<void(const PeerEvent&)> callback) {
    core_->set_peer_callback(std::move(callback));
  }
  // Names of the remote participants currently alive.
  std::vector<std::string> known_peers() const { return core_->known_peers(); }
  // Names of the remote participants that were removed or dropped and have
  // not come back (a peer with the same name that reappears is alive again).
  std::vector<std::string> lost_peers() const { return core_->lost_peers(); }
  // Wait until a peer named `name` is lost / discovered; false on timeout.
  bool wait_peer_lost(std::string_view name, std::chrono::steady_clock::duration timeout) const {
    return core_->wait_peer(name, true, std::chrono::steady_clock::now() + timeout);
  }
  bool wait_peer_discovered(std::string_view name,
                            std::chrono::steady_clock::duration timeout) const {
    return core_->wait_peer(name, false, std::chrono::steady_clock::now() + timeout);
  }

  const std::shared_ptr<detail::ParticipantCore>& core() const { return core_; }

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
};

}  // namespace fahv::transport
