// observer_probe: a second DDS process that reads fahvsim topics as a ROS 2
// subscriber with the default QoS does (reliable, keep last 10, volatile), and
// prints what it received as JSON, for the observer tests:
//
//   observer_probe --domain N --name PARTICIPANT [--ros PROFILE] [--depth 10]
//                  [--work-us U] [--timeout S] [--watch TOPIC]... TOPIC...
//
// TOPIC: a DDS name of a fahvsim per-step or monitor topic ("rt/fahv/plant/state",
// "rt/fahv/monitor/control", ...). --work-us spends U µs on each sample in the
// listener, as a slow reader (ros2 topic echo formats every message) does.
// --watch TOPIC: read and counted like TOPIC, but the probe does not wait for
// a final state on it (a topic expected to stay silent).
// --keep-all: the reader keeps all (Fast DDS's default resource limit of 5000
// samples, as `ros2 topic echo --qos-history keep_all` gets), so a reader that
// does not take its samples fast enough stops acknowledging them (with
// --work-us 5000: a 5 ms/sample consumer).
// --stall: the reader never takes a sample (a paused tool); the probe runs
// until it is killed.
// --ros PROFILE: the participant is set up as rmw_fastrtps sets up a ROS 2
// process (ros_profile() below names the source lines it follows):
//   humble           ROS 2 Humble with ROS_LOCALHOST_ONLY=1 (the default)
//   jazzy-localhost  ROS 2 Jazzy with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
//   jazzy-subnet     ROS 2 Jazzy with the default range (SUBNET)
// The probe also reads the DDS topic ros_discovery_info as rmw_dds_common's
// graph cache does, and lists the ROS nodes each participant announced.
// Ends once a PlantState with status != 0 arrived on every PlantState topic
// read (but not watched) and 1 s passed without data, or after --timeout
// (exit 1). Output, with the samples counted by the flight id the writer's
// participant announced in its user data ("flight=ID"; "?" if none):
//   {"topics": {"rt/...": {"received": N, "flights": {"ID": n, ...}, "steps": [k0, ...]}},
//    "nodes": [{"flight": "ID", "namespace": "/...", "name": "..."}, ...]}
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fahv_msgs/msg/Control.h"
#include "fahv_msgs/msg/ControlPubSubTypes.h"
#include "fahv_msgs/msg/PlantState.h"
#include "fahv_msgs/msg/PlantStatePubSubTypes.h"
#include "fahv_msgs/msg/Reference.h"
#include "fahv_msgs/msg/ReferencePubSubTypes.h"
#include "rmw_dds_common/msg/ParticipantEntitiesInfo.h"
#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<Clock::rep> g_last_data{0};

// The flight id each discovered participant announced ("enclave=/;fahvsim=1;
// flight=ID;host=H;pid=P;" in its user data), by GUID prefix.
class Flights : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    const auto& ud = info.info.m_userData.data_vec();
    const std::string text(ud.begin(), ud.end());
    std::string flight = "?";
    if (const auto at = text.find("flight="); at != std::string::npos) {
      const auto from = at + std::string_view("flight=").size();
      flight = text.substr(from, text.find(';', from) - from);
    }
    std::lock_guard lock(mutex_);
    flights_[info.info.m_guid.guidPrefix] = flight;
  }
  std::string of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const {
    std::lock_guard lock(mutex_);
    const auto it = flights_.find(prefix);
    return it == flights_.end() ? "?" : it->second;
  }

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> flights_;
};
Flights g_flights;

void busy_wait_us(int us) {
  if (us <= 0) return;
  const auto until = Clock::now() + std::chrono::microseconds(us);
  while (Clock::now() < until) {
  }
}

struct TopicRead {
  std::string name;
  std::mutex mutex;
  std::vector<unsigned long long> steps;
  std::map<std::string, std::size_t> flights;  // samples by the writer's flight id
  bool final_seen = false;
  bool is_state = false;
  bool watched = false;  // not waited for
};

template <class T>
class Listener : public fdds::DataReaderListener {
 public:
  Listener(TopicRead& out, int work_us, bool stall) : out_(out), work_us_(work_us), stall_(stall) {}
  void on_data_available(fdds::DataReader* reader) override {
    if (stall_) return;  // nothing taken: the history fills and acknowledgments stop
    T sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      busy_wait_us(work_us_);
      const std::string flight = g_flights.of(info.sample_identity.writer_guid().guidPrefix);
      std::lock_guard lock(out_.mutex);
      out_.steps.push_back(sample.step());
      ++out_.flights[flight];
      if constexpr (std::is_same_v<T, fahv_msgs::msg::PlantState>) {
        if (sample.status() != 0) out_.final_seen = true;
      }
      g_last_data = Clock::now().time_since_epoch().count();
    }
  }

 private:
  TopicRead& out_;
  int work_us_;
  bool stall_;
};

// The participant QoS of a ROS 2 process under rmw_fastrtps, for each
// distribution and discovery range.
bool ros_profile(const std::string& profile, fdds::DomainParticipantQos& pq) {
  namespace frtps = eprosima::fastdds::rtps;
  using eprosima::fastrtps::rtps::IPLocator;
  using eprosima::fastrtps::rtps::Locator_t;
  // Both distributions start from the factory's default QoS after
  // load_profiles() (jazzy participant.cpp 161-163, humble 158-160).
  fdds::DomainParticipantFactory::get_instance()->load_profiles();
  pq = fdds::DomainParticipantFactory::get_instance()->get_default_participant_qos();
  if (profile == "humble") {
    // ros2/rmw_fastrtps humble, rmw_fastrtps_shared_cpp/src/participant.cpp
    // 165-177 (localhost_only): no builtin transports; UDPv4 whitelisted to
    // 127.0.0.1, then shared memory. Discovery stays Fast DDS's default
    // (multicast locators, default initial peers).
    pq.transport().use_builtin_transports = false;
    auto udp = std::make_shared<frtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    pq.transport().user_transports.push_back(udp);
    pq.transport().user_transports.push_back(
        std::make_shared<frtps::SharedMemTransportDescriptor>());
    return true;
  }
  if (profile == "jazzy-localhost") {
    // ros2/rmw_fastrtps jazzy, rmw_fastrtps_shared_cpp/src/participant.cpp
    // 185-207 (RMW_AUTOMATIC_DISCOVERY_RANGE_LOCALHOST): no metatraffic
    // multicast; one metatraffic unicast locator of address 0.0.0.0 (Fast DDS
    // expands it to every non-loopback interface); no builtin transports;
    // shared memory, then UDPv4 without a whitelist and
    // maxInitialPeersRange 32; and 247-252: 127.0.0.1 as the initial peer.
    pq.wire_protocol().builtin.metatrafficMulticastLocatorList.clear();
    pq.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(Locator_t());
    pq.transport().use_builtin_transports = false;
    pq.transport().user_transports.push_back(
        std::make_shared<frtps::SharedMemTransportDescriptor>());
    auto udp = std::make_shared<frtps::UDPv4TransportDescriptor>();
    udp->maxInitialPeersRange = 32;
    pq.transport().user_transports.push_back(udp);
    Locator_t peer;
    IPLocator::setIPv4(peer, "127.0.0.1");
    pq.wire_protocol().builtin.initialPeersList.push_back(peer);
    return true;
  }
  if (profile == "jazzy-subnet") {
    // ros2/rmw_fastrtps jazzy, participant.cpp 208-210: "use the default
    // FastDDS behaviour" (builtin UDPv4 on every interface and shared
    // memory, multicast discovery); 221-245 and 255-264 add initial peers
    // only for ROS_STATIC_PEERS, which this profile has none of.
    return true;
  }
  return false;
}

// ROS nodes by participant, from ros_discovery_info (rmw_dds_common's graph
// cache reads it the same way: reliable, transient local).
class GraphReader : public fdds::DataReaderListener {
 public:
  struct Node {
    std::string flight, ns, name;
  };
  void on_data_available(fdds::DataReader* reader) override {
    rmw_dds_common::msg::ParticipantEntitiesInfo info;
    fdds::SampleInfo si;
    while (reader->take_next_sample(&info, &si) == ReturnCode_t::RETCODE_OK) {
      if (!si.valid_data) continue;
      eprosima::fastrtps::rtps::GuidPrefix_t prefix;
      std::copy_n(info.gid().data().begin(), 12, prefix.value);
      std::vector<Node> nodes;
      for (const auto& n : info.node_entities_info_seq())
        nodes.push_back(
            {g_flights.of(prefix), n.node_namespace().to_string(), n.node_name().to_string()});
      std::lock_guard lock(mutex_);
      by_participant_[prefix] = nodes;
    }
  }
  std::vector<Node> nodes() const {
    std::lock_guard lock(mutex_);
    std::vector<Node> out;
    for (const auto& [prefix, nodes] : by_participant_)
      out.insert(out.end(), nodes.begin(), nodes.end());
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::vector<Node>> by_participant_;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "observer_probe: %s\nusage: observer_probe --domain N --name PARTICIPANT "
               "[--ros humble|jazzy-localhost|jazzy-subnet] [--depth 10] [--keep-all] [--stall] "
               "[--work-us U] [--timeout S] [--watch TOPIC]... TOPIC...\n",
               why);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  int domain = -1, depth = 10, work_us = 0;
  double timeout_s = 120.0;
  std::string name, profile = "humble";
  bool keep_all = false, stall = false;
  std::vector<std::string> topics, watched;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("missing value of " + a).c_str());
      return argv[++i];
    };
    if (a == "--domain")
      domain = std::atoi(value().c_str());
    else if (a == "--name")
      name = value();
    else if (a == "--depth")
      depth = std::atoi(value().c_str());
    else if (a == "--work-us")
      work_us = std::atoi(value().c_str());
    else if (a == "--timeout")
      timeout_s = std::atof(value().c_str());
    else if (a == "--ros")
      profile = value();
    else if (a == "--watch")
      watched.push_back(value());
    else if (a == "--keep-all")
      keep_all = true;
    else if (a == "--stall")
      stall = true;
    else if (a.rfind("--", 0) == 0)
      usage(("unknown option " + a).c_str());
    else
      topics.push_back(a);
  }
  if (domain < 0 || name.empty() || topics.empty() || depth < 1) usage("bad arguments");

  fdds::DomainParticipantQos pq;
  if (!ros_profile(profile, pq)) usage(("unknown --ros profile " + profile).c_str());
  pq.name(name);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant =
      factory->create_participant(domain, pq, &g_flights, fdds::StatusMask::none());
  if (participant == nullptr) usage("cannot create the participant");
  fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);

  GraphReader graph;
  fdds::TypeSupport graph_type(new rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType());
  graph_type.register_type(participant);
  fdds::Topic* graph_topic = participant->create_topic(
      "ros_discovery_info", graph_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::DataReaderQos gq = fdds::DATAREADER_QOS_DEFAULT;
  gq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  gq.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  gq.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  gq.history().depth = 100;
  if (graph_topic == nullptr || subscriber->create_datareader(graph_topic, gq, &graph) == nullptr)
    usage("cannot read ros_discovery_info");

  // rmw's default profile: reliable, keep last 10, volatile.
  fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
  rq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  rq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  rq.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  rq.history().depth = depth;
  if (keep_all) rq.history().kind = fdds::KEEP_ALL_HISTORY_QOS;  // resource limits: Fast DDS's

  std::vector<std::unique_ptr<TopicRead>> reads;
  std::vector<std::unique_ptr<fdds::DataReaderListener>> listeners;
  std::vector<fdds::TypeSupport> types;
  const std::size_t waited = topics.size();
  topics.insert(topics.end(), watched.begin(), watched.end());
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const std::string& t = topics[i];
    auto read = std::make_unique<TopicRead>();
    read->name = t;
    read->watched = i >= waited;
    fdds::TypeSupport type;
    if (t.find("plant/state") != std::string::npos) {
      type = fdds::TypeSupport(new fahv_msgs::msg::PlantStatePubSubType());
      listeners.push_back(
          std::make_unique<Listener<fahv_msgs::msg::PlantState>>(*read, work_us, stall));
      read->is_state = true;
    } else if (t.find("control") != std::string::npos) {
      type = fdds::TypeSupport(new fahv_msgs::msg::ControlPubSubType());
      listeners.push_back(
          std::make_unique<Listener<fahv_msgs::msg::Control>>(*read, work_us, stall));
    } else if (t.find("reference") != std::string::npos) {
      type = fdds::TypeSupport(new fahv_msgs::msg::ReferencePubSubType());
      listeners.push_back(
          std::make_unique<Listener<fahv_msgs::msg::Reference>>(*read, work_us, stall));
    } else {
      usage(("no type known for topic " + t).c_str());
    }
    type.register_type(participant);
    fdds::Topic* topic =
        participant->create_topic(t, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) usage(("cannot create topic " + t).c_str());
    if (subscriber->create_datareader(topic, rq, listeners.back().get()) == nullptr)
      usage(("cannot create a reader on " + t).c_str());
    types.push_back(type);
    reads.push_back(std::move(read));
  }

  const auto start = Clock::now();
  int rc = 0;
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    bool all_final = true;
    bool any_state = false;
    for (auto& r : reads) {
      if (!r->is_state || r->watched) continue;
      any_state = true;
      std::lock_guard lock(r->mutex);
      all_final = all_final && r->final_seen;
    }
    const auto last = Clock::time_point(Clock::duration(g_last_data.load()));
    const bool quiet = g_last_data.load() != 0 && Clock::now() - last > std::chrono::seconds(1);
    if (quiet && (!any_state || all_final) && !stall) break;
    if (Clock::now() - start > std::chrono::duration<double>(timeout_s)) {
      std::fprintf(stderr, "observer_probe: timed out after %g s\n", timeout_s);
      rc = 1;
      break;
    }
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);

  std::printf("{\"topics\": {");
  for (std::size_t i = 0; i < reads.size(); ++i) {
    auto& r = *reads[i];
    std::printf("%s\"%s\": {\"received\": %zu, \"flights\": {", i ? ", " : "", r.name.c_str(),
                r.steps.size());
    std::size_t n = 0;
    for (const auto& [flight, count] : r.flights)
      std::printf("%s\"%s\": %zu", n++ ? ", " : "", flight.c_str(), count);
    std::printf("}, \"steps\": [");
    for (std::size_t k = 0; k < r.steps.size(); ++k)
      std::printf("%s%llu", k ? "," : "", r.steps[k]);
    std::printf("]}");
  }
  std::printf("}, \"nodes\": [");
  const auto nodes = graph.nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i)
    std::printf("%s{\"flight\": \"%s\", \"namespace\": \"%s\", \"name\": \"%s\"}", i ? ", " : "",
                nodes[i].flight.c_str(), nodes[i].ns.c_str(), nodes[i].name.c_str());
  std::printf("]}\n");
  return rc;
}
