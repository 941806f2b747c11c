// recorder_node: records every fahvsim topic (and any topic named with --topic)
// to an MCAP file (ros2 profile), as the serialized CDR bytes received. State,
// reference and control are read from their batch feeds (topic::batch_feeds, 64
// samples per message, so recording costs the loop little) and each sample is
// written on the per-step channel, serialized as its per-step writer does.
//
//   recorder_node --domain N --out FILE.mcap [--topic DDS_OR_ROS_NAME[=TYPE]]...
//                 [--compression zstd|lz4|none] [--grace S] [--flush-period S]
//
// Threads: Fast DDS listener threads only push samples to a queue; the main
// thread owns the McapWriter (writes, flushes a chunk every --flush-period of
// wall time, creates the readers of late-discovered topics, decides the end).
//
// End of the run (the file is always finalized: summary, footer):
//   * normal end: the plant's final PlantState (status != 0) was recorded and
//     then every fahvsim writer left, or --grace seconds passed without data;
//     exit 0;
//   * SIGINT / SIGTERM: exit 0;
//   * a lockstep node (plant, reference, controller) dropped (lease expired:
//     killed or crashed) before the final state, or any of them left and no data
//     came for --grace seconds: exit 3 (kExitPeerLost).
// Errors (cannot create the file, DDS failure): a sentence on stderr, exit 1.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "fahv/recording/compression.hpp"
#include "fahv/recording/mcap_writer.hpp"
#include "fahv/recording/msg_schema.hpp"
#include "fahv/transport/batch_codec.hpp"
#include "fahv/transport/participant.hpp"
#include "fahv/transport/qos.hpp"
#include "fahv/transport/raw_reader.hpp"
#include "fahv/transport/signals.hpp"
#include "fahv/transport/topics.hpp"

namespace {

namespace tr = fahv::transport;
namespace rec = fahv::recording;
using Clock = std::chrono::steady_clock;

constexpr int kExitPeerLost = 3;
// Offset of PlantState.status in the CDR payload (after the 4-byte
// encapsulation header), from the IDL layout with XCDR1 alignment:
// stamp{int32 sec @0, uint32 nanosec @4}, uint64 step @8, double t @16,
// double x[9] @24, y[2] @96, u[2] @112, uint8 status @128.
// tests/e2e/recorder checks it against the generated serializer.
constexpr std::size_t kPlantStatusOffset = 128;

struct Item {
  std::size_t stream = 0;  // index into Recorder::streams_
  tr::RawSample sample;
};

// Listener threads push without waking the writer thread: it drains the queue
// every kDrainPeriod (one wake-up per period instead of one per sample keeps
// the recorder's CPU share small next to the lockstep nodes).
constexpr auto kDrainPeriod = std::chrono::milliseconds(50);

class SampleQueue {
 public:
  void push(Item&& item) {
    std::lock_guard lock(mutex_);
    items_.push_back(std::move(item));
  }
  // Moves every queued item to `out` (which must be empty).
  void take_all(std::deque<Item>& out) {
    std::lock_guard lock(mutex_);
    out.swap(items_);
  }

 private:
  std::mutex mutex_;
  std::deque<Item> items_;
};

struct Stream {
  std::string dds_topic;
  std::string ros_topic;
  std::string type_name;  // DDS type name
  tr::QosProfile profile = tr::QosProfile::lockstep;
  bool fahvsim = false;  // stamped fahvsim type (first field builtin_interfaces/Time)
  bool plant_state = false;
  bool clock = false;
  std::string batch_type;  // non-empty: the reader gets batches of this DDS type
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t count = 0;
  std::unique_ptr<tr::RawReader> reader;
};

struct PendingTopic {
  std::string dds_topic;
};

std::string dds_name_of(const std::string& name) {
  if (name.rfind("rt/", 0) == 0) return name;
  if (!name.empty() && name.front() == '/') return "rt" + name;
  return "rt/" + name;
}

std::string ros_name_of(const std::string& dds) {
  if (dds.rfind("rt/", 0) == 0) return dds.substr(2);
  return dds;
}

// Reads the builtin_interfaces/Time at the start of a CDR payload.
std::optional<std::uint64_t> stamp_ns(const std::vector<std::byte>& d) {
  if (d.size() < 12) return std::nullopt;
  const bool little = (static_cast<unsigned>(d[1]) & 1U) != 0;
  auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) {
      const auto b =
          static_cast<std::uint32_t>(d[at + static_cast<std::size_t>(little ? i : 3 - i)]);
      v |= b << (8 * i);
    }
    return v;
  };
  const auto sec = static_cast<std::int32_t>(u32(4));
  const std::uint32_t nsec = u32(8);
  if (sec < 0) return std::nullopt;
  return static_cast<std::uint64_t>(sec) * 1000000000ULL + nsec;
}

class Recorder {
 public:
  Recorder(int domain, const std::string& out, rec::McapWriterOptions mcap_options, double grace_s,
           double flush_period_s)
      : writer_(out, mcap_options),
        participant_(domain, std::string(tr::node::recorder)),
        discovery_(participant_),
        grace_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(grace_s))),
        flush_period_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(flush_period_s))) {
    participant_.set_peer_callback([this](const tr::PeerEvent& e) {
      if (e.kind == tr::PeerEvent::Kind::dropped && is_lockstep_node(e.name)) {
        std::lock_guard lock(peer_mutex_);
        dropped_.insert(e.name);
      }
    });
    streams_.reserve(16);  // readers hold their index, never a pointer
    // State, reference and control come from their batch feeds (same
    // samples, one message per 64 steps: recording costs the loop a send per
    // batch, not per step); each sample is recorded on the per-step channel.
    for (const tr::TopicInfo& t : tr::topic::all) {
      add_stream(std::string(t.dds_name), std::string(t.dds_type), t.qos, true,
                 std::string(t.ros_type), tr::topic::batch_feed_of(t));
    }
  }

  ~Recorder() { participant_.set_peer_callback(nullptr); }
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // NAME or NAME=TYPE (TYPE as DDS "pkg::msg::dds_::T_" or ROS "pkg/msg/T").
  void add_topic_argument(const std::string& arg) {
    const auto eq = arg.find('=');
    const std::string dds = dds_name_of(arg.substr(0, eq));
    if (tr::find_topic(dds)) return;  // recorded anyway
    for (const auto& s : streams_) {
      if (s.dds_topic == dds) return;
    }
    if (eq != std::string::npos) {
      const std::string type = tr::dds_type_from_ros(arg.substr(eq + 1));
      add_stream(dds, type, tr::QosProfile::lockstep, false, tr::ros_type_from_dds(type));
    } else {
      pending_.push_back({dds});
      std::fprintf(stderr, "recorder_node: waiting for a writer of %s to learn its type.\n",
                   dds.c_str());
    }
  }

  int run() {
    std::fprintf(stderr, "recorder_node: recording %zu topic(s) on DDS domain %d to %s.\n",
                 streams_.size(), participant_.domain_id(), writer_.path().c_str());
    std::deque<Item> batch;
    auto last_flush = Clock::now();
    auto last_data = Clock::now();
    bool any_data = false;
    int exit_code = 0;
    std::string reason;
    for (;;) {
      std::this_thread::sleep_for(kDrainPeriod);
      queue_.take_all(batch);
      const auto now = Clock::now();
      if (!batch.empty()) {
        last_data = now;
        any_data = true;
      }
      for (Item& item : batch) write(item);
      batch.clear();
      if (now - last_flush >= flush_period_) {
        writer_.flush_chunk();
        last_flush = now;
      }
      resolve_pending();

      if (tr::stop_requested()) {
        reason = "stop signal";
        break;
      }
      if (final_seen_) {
        if (all_writers_gone()) {
          reason = "the plant's final state was recorded and every writer left";
          break;
        }
        if (now - last_data >= grace_) {
          reason = "the plant's final state was recorded and no data came for the grace period";
          break;
        }
        continue;
      }
      if (auto dropped = first_dropped()) {
        reason =
            "lockstep peer " + *dropped + " was lost (participant dropped) before the final state";
        exit_code = kExitPeerLost;
        break;
      }
      if (any_data && now - last_data >= grace_ && any_lockstep_peer_lost()) {
        reason =
            "a lockstep peer left before the final state and no data came for the grace period";
        exit_code = kExitPeerLost;
        break;
      }
    }
    // Readers first (no more callbacks), then everything still queued.
    for (auto& s : streams_) s.reader.reset();
    queue_.take_all(batch);
    for (Item& item : batch) write(item);
    writer_.close();
    std::string counts;
    for (const auto& s : streams_) {
      counts += (counts.empty() ? "" : ", ") + s.ros_topic + " " + std::to_string(s.count);
    }
    std::fprintf(stderr, "recorder_node: %s; wrote %s (%s).\n", reason.c_str(),
                 writer_.path().c_str(), counts.c_str());
    return exit_code;
  }

 private:
  static bool is_lockstep_node(const std::string& name) {
    return name == tr::node::plant || name == tr::node::reference || name == tr::node::controller;
  }

  std::uint16_t schema_for(const std::string& ros_type) {
    if (auto it = schemas_.find(ros_type); it != schemas_.end()) return it->second;
    std::uint16_t id = 0;
    try {
      id = writer_.add_schema(ros_type, "ros2msg",
                              rec::build_ros2msg_schema(rec::default_idl_dir(), ros_type));
    } catch (const rec::McapError&) {
      throw;
    } catch (const std::exception& e) {
      // No .msg for this type: a schema without definition (encoding "" as the
      // MCAP spec says for "no schema available").
      std::fprintf(stderr,
                   "recorder_node: no message definition for %s (%s): recording it without one.\n",
                   ros_type.c_str(), e.what());
      id = writer_.add_schema(ros_type, "", "");
    }
    schemas_.emplace(ros_type, id);
    return id;
  }

  // A channel for topic `dds`; its reader subscribes to `dds`, or to `batch`
  // (whose samples are unpacked onto this channel).
  void add_stream(const std::string& dds, const std::string& type, tr::QosProfile profile,
                  bool fahvsim, const std::string& ros_type,
                  std::optional<tr::TopicInfo> batch = std::nullopt) {
    Stream s;
    if (batch) s.batch_type = std::string(batch->dds_type);
    s.dds_topic = dds;
    s.ros_topic = ros_name_of(dds);
    s.type_name = type;
    s.profile = profile;
    s.fahvsim = fahvsim;
    s.plant_state = dds == tr::topic::plant_state.dds_name;
    s.clock = dds == tr::topic::clock.dds_name;
    s.channel =
        writer_.add_channel(schema_for(ros_type), s.ros_topic, "cdr",
                            {{"offered_qos_profiles", tr::offered_qos_profiles_yaml(profile)}});
    const std::size_t index = streams_.size();
    streams_.push_back(std::move(s));
    SampleQueue* q = &queue_;
    streams_.back().reader = std::make_unique<tr::RawReader>(
        participant_,
        batch ? tr::RawReaderOptions{std::string(batch->dds_name), std::string(batch->dds_type),
                                     batch->qos, true}
              : tr::RawReaderOptions{dds, type, profile, true},
        [q, index](tr::RawSample&& sample) {
          q->push(Item{index, std::move(sample)});
        });
  }

  void resolve_pending() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (auto w = discovery_.find(it->dds_topic)) {
        std::fprintf(stderr, "recorder_node: %s has type %s: recording it.\n", w->dds_topic.c_str(),
                     w->type_name.c_str());
        add_stream(w->dds_topic, w->type_name,
                   w->reliable ? tr::QosProfile::lockstep : tr::QosProfile::best_effort, false,
                   tr::ros_type_from_dds(w->type_name));
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
  }

  void write(Item& item) {
    Stream& s = streams_[item.stream];
    if (s.batch_type.empty()) {
      write_one(s, item.sample.data, item.sample.reception_ns);
      return;
    }
    for (const auto& one : tr::split_batch(s.batch_type, item.sample.data))
      write_one(s, one, item.sample.reception_ns);
  }

  void write_one(Stream& s, const std::vector<std::byte>& d, std::int64_t reception_ns) {
    std::optional<std::uint64_t> t;
    if (s.fahvsim) t = stamp_ns(d);
    if (t && s.clock) last_clock_ns_ = *t;
    if (!t && last_clock_ns_) t = last_clock_ns_;
    const std::uint64_t time =
        t.value_or(static_cast<std::uint64_t>(std::max<std::int64_t>(0, reception_ns)));
    writer_.write(s.channel, ++s.sequence, time, time, d);
    ++s.count;
    if (s.plant_state && d.size() > 4 + kPlantStatusOffset &&
        static_cast<unsigned>(d[4 + kPlantStatusOffset]) != 0) {
      final_seen_ = true;
    }
  }

  bool all_writers_gone() const {
    return std::all_of(streams_.begin(), streams_.end(), [](const Stream& s) {
      return !s.fahvsim || s.reader == nullptr || s.reader->matched_count() == 0;
    });
  }

  std::optional<std::string> first_dropped() const {
    std::lock_guard lock(peer_mutex_);
    if (dropped_.empty()) return std::nullopt;
    return *dropped_.begin();
  }

  bool any_lockstep_peer_lost() const {
    const auto lost = participant_.lost_peers();
    return std::any_of(lost.begin(), lost.end(),
                       [](const std::string& n) { return is_lockstep_node(n); });
  }

  rec::McapWriter writer_;  // destroyed last: closes the file even after an exception
  tr::Participant participant_;
  tr::WriterDiscovery discovery_;
  SampleQueue queue_;
  std::vector<Stream> streams_;  // readers are destroyed before the queue
  std::vector<PendingTopic> pending_;
  std::map<std::string, std::uint16_t> schemas_;
  std::optional<std::uint64_t> last_clock_ns_;
  bool final_seen_ = false;
  Clock::duration grace_;
  Clock::duration flush_period_;
  mutable std::mutex peer_mutex_;
  std::set<std::string> dropped_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "recorder_node: records every fahvsim topic (and --topic ones) to MCAP (ros2 profile)"};
  int domain = 0;
  std::string out;
  std::vector<std::string> topics;
  std::string compression = "zstd";
  double grace_s = 1.0;
  double flush_period_s = 0.5;
  bool overwrite = false;
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--out", out, "MCAP file to write")->required();
  app.add_option("--topic", topics,
                 "extra topic to record, DDS (rt/...) or ROS (/...) name, optionally NAME=TYPE; "
                 "without a type "
                 "it is learned from the first discovered writer");
  app.add_option("--compression", compression, "chunk compression")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  app.add_option("--grace", grace_s,
                 "seconds without data after the final state (or after a peer left) before "
                 "finishing")
      ->check(CLI::PositiveNumber);
  app.add_option("--flush-period", flush_period_s,
                 "write the open chunk at least this often (wall seconds)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--overwrite", overwrite, "replace an existing output file");
  CLI11_PARSE(app, argc, argv);

  try {
    tr::install_stop_signals();
    rec::McapWriterOptions options;
    options.compression = rec::parse_compression(compression);
    options.overwrite = overwrite;
    Recorder recorder(domain, out, options, grace_s, flush_period_s);
    for (const auto& t : topics) recorder.add_topic_argument(t);
    return recorder.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "recorder_node: %s\n", e.what());
    return 1;
  }
}
