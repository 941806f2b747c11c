#include "fahv/transport/qos.hpp"

#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "fahv/config/name_table.hpp"
#include "fahv/recording/msg_schema.hpp"
#include "fahv/recording/type_hash.hpp"

namespace fahv::transport {
namespace dds = eprosima::fastdds::dds;

namespace {

struct Settings {
  bool reliable;
  bool keep_all;
  std::int32_t depth;         // KEEP_LAST depth (ignored with KEEP_ALL)
  std::int32_t max_samples;   // resource limits
  bool asynchronous;          // writer publish mode
  std::int32_t heartbeat_ms;  // reliable writers' heartbeat period
  // Observable lane: the writer keeps the last max_samples (KEEP_LAST), so a
  // reader that does not keep up loses its oldest samples and never holds
  // write() (readers stay KEEP_ALL).
  bool writer_keep_last = false;
};

Settings settings(QosProfile profile) {
  switch (profile) {
    case QosProfile::lockstep:
      return {true, true, 1, kLockstepMaxSamples, false, 20};
    case QosProfile::lookahead:
      return {true, true, 1, kLockstepMaxSamples, true, 20, true};
    case QosProfile::batch:
      // A slot holds 64 steps, so acknowledgements can come five times slower;
      // fewer heartbeats wake the recorder less.
      return {true, true, 1, kBatchMaxSamples, true, 100, true};
    case QosProfile::best_effort:
      return {false, false, 1, 1, false, 20};
  }
  throw std::invalid_argument("fahv::transport: unknown QoS profile.");
}

eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds d) {
  const auto s = std::chrono::duration_cast<std::chrono::seconds>(d);
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(s.count()),
                                        static_cast<std::uint32_t>((d - s).count()));
}

// What topics, writers and readers all carry: reliability, durability, history
// and its resource limits.
template <class Qos>
void apply_delivery(Qos& q, const Settings& s) {
  q.reliability().kind =
      s.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = s.keep_all ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = s.depth;
  q.resource_limits().max_samples = s.max_samples;
  q.resource_limits().max_instances = 1;  // unkeyed types: one instance
  q.resource_limits().max_samples_per_instance = s.max_samples;
  q.resource_limits().allocated_samples = s.max_samples;
}

// Writers and readers: delivery plus the endpoint-only policies.
template <class Qos>
void apply_common(Qos& q, const Settings& s) {
  apply_delivery(q, s);
  q.deadline().period = eprosima::fastrtps::c_TimeInfinite;
  q.lifespan().duration = eprosima::fastrtps::c_TimeInfinite;
  q.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
  q.liveliness().lease_duration = eprosima::fastrtps::c_TimeInfinite;
  q.liveliness().announcement_period = eprosima::fastrtps::c_TimeInfinite;
  q.ownership().kind = dds::SHARED_OWNERSHIP_QOS;
  // Data-sharing delivery is off: to a volatile reader it skips samples written
  // before the reader had matched the writer (a start-up race that lost x_0), while
  // the RTPS reliability protocol resends them; measured, it was also slower
  // here than UDP loopback.
  q.data_sharing().off();
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE;
}

}  // namespace

std::string_view to_string(QosProfile profile) {
  static const config::NameTable<QosProfile> table{{"lockstep", QosProfile::lockstep},
                                                   {"lookahead", QosProfile::lookahead},
                                                   {"batch", QosProfile::batch},
                                                   {"best_effort", QosProfile::best_effort}};
  return table.name(profile);
}

dds::TopicQos topic_qos(QosProfile profile) {
  const Settings s = settings(profile);
  dds::TopicQos q = dds::TOPIC_QOS_DEFAULT;
  apply_delivery(q, s);
  return q;
}

std::string ros_type_of_dds_type(std::string_view dds_type) {
  std::string out;
  while (!dds_type.empty()) {
    const auto sep = dds_type.find("::");
    std::string_view part = dds_type.substr(0, sep);
    dds_type = sep == std::string_view::npos ? std::string_view{} : dds_type.substr(sep + 2);
    if (part == "dds_") continue;
    if (dds_type.empty() && part.ends_with('_')) part.remove_suffix(1);
    if (!out.empty()) out += '/';
    out += part;
  }
  return out;
}

std::string type_hash_user_data(std::string_view dds_type) {
  static std::mutex mutex;
  static std::map<std::string, std::string, std::less<>> cache;
  std::lock_guard lock(mutex);
  if (auto it = cache.find(dds_type); it != cache.end()) return it->second;
  std::string user_data;
  try {
    user_data = "typehash=" +
                recording::rihs01_hash_from_idl(recording::default_idl_dir(),
                                                ros_type_of_dds_type(dds_type)) +
                ";";
  } catch (const std::exception&) {
    user_data.clear();  // no .msg for this type: no hash, as rmw without one
  }
  cache.emplace(std::string(dds_type), user_data);
  return user_data;
}

namespace {
template <class EntityQos>
void set_type_hash(EntityQos& q, std::string_view dds_type) {
  if (dds_type.empty()) return;
  const std::string ud = type_hash_user_data(dds_type);
  q.user_data().setValue(std::vector<eprosima::fastrtps::rtps::octet>(ud.begin(), ud.end()));
}
}  // namespace

dds::DataWriterQos writer_qos(QosProfile profile, std::string_view dds_type) {
  const Settings s = settings(profile);
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  apply_common(q, s);
  set_type_hash(q, dds_type);
  if (s.writer_keep_last) {
    q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = s.max_samples;
  }
  // A full KEEP_ALL history blocks write() this long before it fails.
  q.reliability().max_blocking_time = to_duration(kLockstepMaxBlocking);
  // Synchronous: write() hands the sample to the transport in the calling
  // thread (no extra wake-up per hop). Asynchronous (lookahead): write() only
  // queues it and Fast DDS's sender thread packs what is queued into as few
  // datagrams as fit, so a burst costs each reader one wake-up, not one per sample.
  q.publish_mode().kind =
      s.asynchronous ? dds::ASYNCHRONOUS_PUBLISH_MODE : dds::SYNCHRONOUS_PUBLISH_MODE;
  // Heartbeats every 20 ms (batch: 100 ms): a sample a reader missed is repaired well within the
  // 2 s peer timeout, and acknowledgements free history slots quickly (the
  // Fast DDS default is 3 s).
  q.reliable_writer_qos().times.heartbeatPeriod =
      eprosima::fastrtps::Duration_t(0, static_cast<std::uint32_t>(s.heartbeat_ms) * 1000000u);
  // A NACK is answered at once (Fast DDS waits 5 ms by default): on a lossy
  // link each lost datagram costs one heartbeat period, not that plus 10 ms.
  q.reliable_writer_qos().times.nackResponseDelay = eprosima::fastrtps::Duration_t(0, 0);
  return q;
}

dds::DataReaderQos reader_qos(QosProfile profile, std::string_view dds_type) {
  const Settings s = settings(profile);
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  apply_common(q, s);
  set_type_hash(q, dds_type);
  // A heartbeat that shows a gap is answered at once (default 5 ms).
  q.reliable_reader_qos().times.heartbeatResponseDelay = eprosima::fastrtps::Duration_t(0, 0);
  return q;
}

std::string describe_qos(QosProfile profile) {
  const Settings s = settings(profile);
  std::ostringstream o;
  o << "reliability: " << (s.reliable ? "reliable" : "best effort") << "\n"
    << "durability: volatile\n"
    << "history: "
    << (s.keep_all ? "keep all, bounded by resource limits"
                   : "keep last " + std::to_string(s.depth))
    << "\n"
    << "resource limits: max_samples " << s.max_samples
    << ", max_instances 1, max_samples_per_instance " << s.max_samples << ", preallocated\n";
  if (s.writer_keep_last) {
    o << "writer history: keep last " << s.max_samples
      << " (a reader that does not keep up loses its oldest samples, reported by the writer's "
         "node; it never holds the loop)\n";
  } else if (s.reliable && s.keep_all) {
    o << "max blocking time: " << kLockstepMaxBlocking.count()
      << " s (publish fails when a reader leaves every slot unacknowledged that long)\n";
  }
  o << "deadline: infinite\n"
    << "lifespan: infinite\n"
    << "liveliness: automatic, lease infinite (peer loss: participant lease 1 s)\n"
    << "data-sharing: off (the reliability protocol repairs start-up races; UDPv4 transport)\n"
    << "heartbeat period: " << s.heartbeat_ms << " ms (writers)\n"
    << "memory policy: preallocated\n"
    << "publish mode: "
    << (s.asynchronous ? "asynchronous (bursts packed into few datagrams)" : "synchronous") << "\n";
  return o.str();
}

std::string offered_qos_profiles_yaml(QosProfile profile) {
  const Settings s = settings(profile);
  // rosbag2 bag metadata version 9 (ROS 2 Jazzy): enums as rmw's strings
  // (rmw_qos_*_policy_to_str); durations as sec/nsec, RMW_DURATION_INFINITE
  // for infinite.
  const char* infinite = "    sec: 9223372036\n    nsec: 854775807\n";
  std::ostringstream o;
  const bool keep_all = s.keep_all && !s.writer_keep_last;
  o << "- history: " << (keep_all ? "keep_all" : "keep_last") << "\n"
    << "  depth: "
    << (keep_all             ? 0
        : s.writer_keep_last ? s.max_samples
                             : s.depth)
    << "\n"
    << "  reliability: " << (s.reliable ? "reliable" : "best_effort") << "\n"
    << "  durability: volatile\n"
    << "  deadline:\n"
    << infinite << "  lifespan:\n"
    << infinite << "  liveliness: automatic\n"
    << "  liveliness_lease_duration:\n"
    << infinite << "  avoid_ros_namespace_conventions: false\n";
  return o.str();
}

}  // namespace fahv::transport
