#include "recorder.hpp"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <exception>
#include <thread>
#include <utility>

#include "bag_files.hpp"
#include "fahv/app/exit_codes.hpp"
#include "fahv/app/signals.hpp"
#include "fahv/recording/cdr_fields.hpp"
#include "fahv/recording/msg_schema.hpp"
#include "fahv/recording/type_hash.hpp"
#include "fahv/transport/batch_codec.hpp"
#include "fahv/transport/qos.hpp"

namespace fahv::recorder_node {
namespace {

namespace tr = fahv::transport;
namespace rec = fahv::recording;

// The main thread drains the queue every kDrainPeriod: one wake-up per period
// instead of one per sample keeps the recorder's CPU share small next to the
// lockstep nodes.
constexpr auto kDrainPeriod = std::chrono::milliseconds(50);

// After a lockstep peer was dropped: how long to wait for the survivors' last
// samples (they notice the loss within their peer timeout, 1.5 s by default, or
// then flush) when they have not all left.
constexpr auto kSurvivorFlushWait = std::chrono::seconds(2);

// Samples per batch message (fahv_msgs/msg/*Batch), and what a survivor keeps
// of its lost peer's samples to re-send (node/rescue_feed.hpp: four batches).
constexpr std::uint64_t kBatchSamples = 64;
constexpr std::uint64_t kRescueKept = 4 * kBatchSamples;
// How far past the reference's look-ahead a feed may be ahead of the others:
// the batches still on their way (one per feed being filled, one in flight).
constexpr std::uint64_t kLeadSlack = 4 * kBatchSamples;

// What the source check needs of a writer, from discovery.
rec::WriterFacts facts_of(const tr::WriterSource& w) {
  rec::WriterFacts f;
  f.guid = tr::guid_text(w.guid);
  f.participant_guid = tr::guid_prefix_text(w.guid);
  f.trusted = w.trusted;
  if (w.participant) {
    f.discovered = true;
    f.participant = w.participant->name;
    f.flight = w.participant->flight;
    f.host = w.participant->host;
    f.pid = w.participant->pid;
  }
  if (w.writer) {
    f.partitions_known = true;
    f.partitions = w.writer->partitions;
  }
  return f;
}

// Where the uint64 "step" of a fahvsim type is in its CDR body, if it has one.
std::optional<std::size_t> step_offset_of(const std::string& ros_type) {
  try {
    return rec::fixed_field_offset(
        rec::parse_ros2msg_schema(ros_type,
                                  rec::build_ros2msg_schema(rec::default_idl_dir(), ros_type)),
        "step");
  } catch (const std::exception&) {
    return std::nullopt;  // no step field (Clock)
  }
}

// The little-endian uint64 at `body_offset` of a CDR message (XCDR1 LE, as
// every fahvsim writer sends), if the message is long enough.
std::optional<std::uint64_t> uint64_at(std::span<const std::byte> cdr, std::size_t body_offset) {
  constexpr std::size_t kHeader = 4;
  if (cdr.size() < kHeader + body_offset + 8) return std::nullopt;
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t>(cdr[kHeader + body_offset + i]) << (8 * i);
  return v;
}

template <typename Duration>
Duration seconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

// RIHS01 hash of a type from the .msg files, or "" (what rosbag2 records when
// it has none) for a type without one.
std::string type_hash_of(const std::string& ros_type) {
  try {
    return rec::rihs01_hash_from_idl(rec::default_idl_dir(), ros_type);
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

Recorder::Recorder(const RecorderOptions& options)
    : writer_(options.out, options.mcap),
      participant_(options.domain, std::string(tr::node::recorder), options.participant),
      discovery_(participant_),
      sources_(
          options.participant.flight_id,
          rec::SourceLimits{options.last_step, options.lookahead_steps + kLeadSlack, kRescueKept}),
      // Where the run's final state shows; the offset follows the .msg, so a
      // changed PlantState layout cannot silently break the end detection.
      plant_status_offset_(rec::plant_state_status_offset(rec::default_idl_dir())),
      grace_(seconds<Clock::duration>(options.grace_s)),
      flush_period_(seconds<Clock::duration>(options.flush_period_s)) {
  bag_metadata_ = options.bag_metadata;
  if (bag_metadata_) check_metadata_yaml_free(writer_.path(), options.mcap.overwrite);
  participant_.set_peer_callback([this](const tr::PeerEvent& e) {
    if (e.kind == tr::PeerEvent::Kind::discovered) return;
    std::lock_guard lock(peer_mutex_);
    lost_prefixes_.insert(e.guid_prefix);
    if (e.kind == tr::PeerEvent::Kind::dropped && is_lockstep_node(e.name)) {
      if (dropped_.empty()) dropped_at_ = Clock::now();
      dropped_.insert(e.name);
    }
  });
  streams_.reserve(16);  // readers hold their index, never a pointer
  // State, reference and control come from their batch feeds (same samples,
  // one message per 64 steps: recording costs the loop a send per batch, not
  // per step); each sample is recorded on the per-step channel.
  for (const tr::TopicInfo& t : tr::topic::all) {
    add_stream(std::string(t.dds_name), std::string(t.dds_type), t.qos, true,
               std::string(t.ros_type), tr::topic::batch_feed_of(t));
  }
  graph_ = std::make_unique<tr::RosGraphAnnouncer>(participant_, std::string(tr::node::recorder));
}

Recorder::~Recorder() {
  graph_.reset();
  participant_.set_peer_callback(nullptr);
}

void Recorder::add_topic_argument(const std::string& arg) {
  const auto eq = arg.find('=');
  const std::string dds = tr::dds_name_of(arg.substr(0, eq));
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

int Recorder::run() {
  std::fprintf(stderr, "recorder_node: recording %zu topic(s) on DDS domain %d to %s.\n",
               streams_.size(), participant_.domain_id(), writer_.path().c_str());
  std::deque<Item> batch;
  auto last_flush = Clock::now();
  auto last_data = Clock::now();
  bool any_data = false;
  int exit_code = app::kExitOk;
  std::string reason;
  for (;;) {
    std::this_thread::sleep_for(kDrainPeriod);
    queue_.take_all(batch);
    const auto now = Clock::now();
    admit_new_writers();  // after the take: every sample's writer has matched
    // Only what is recorded (or held) is data: a forger that keeps sending
    // refused samples does not keep the recording open.
    bool taken = false;
    for (Item& item : batch) taken = write(item) || taken;
    if (taken) {
      last_data = now;
      any_data = true;
    }
    batch.clear();
    release_held(false);
    print_source_notes();
    if (now - last_flush >= flush_period_) {
      writer_.flush_chunk();
      last_flush = now;
    }
    resolve_pending();
    if (auto why = end_reason(now, last_data, any_data, exit_code)) {
      reason = std::move(*why);
      break;
    }
  }
  // Readers first (no more callbacks), then everything still queued.
  admit_new_writers();
  for (auto& s : streams_) s.reader.reset();
  queue_.take_all(batch);
  for (Item& item : batch) write(item);
  release_held(true);
  print_source_notes();
  const std::uint64_t epoch = epoch_ns_.value_or(0);
  // Every writer seen on a fahvsim topic, what was recorded from it and what
  // refused (source_check.hpp), one line each.
  std::map<std::string, std::string> report{
      {"flight_id", participant_.flight_id()},
      {"refused_samples", std::to_string(sources_.refused_total())}};
  for (std::size_t i = 0; i < sources_.sources().size(); ++i) {
    char key[32];
    std::snprintf(key, sizeof key, "source.%03zu", i);
    report[key] = sources_.sources()[i].summary_line();
  }
  writer_.add_metadata(std::string(kSourcesRecord), report);
  const std::map<std::string, std::string> custom{
      {"fahvsim_refused_samples", std::to_string(sources_.refused_total())}};
  add_rosbag2_record(writer_, epoch, custom);
  writer_.close();
  if (bag_metadata_) write_metadata_yaml(writer_, epoch, custom);
  std::string counts;
  for (const auto& s : streams_) {
    counts += (counts.empty() ? "" : ", ") + s.ros_topic + " " + std::to_string(s.count);
    const std::uint64_t repeated = s.feed ? sources_.repeated(*s.feed) : 0;
    if (repeated > 0) counts += " (" + std::to_string(repeated) + " repeated steps left out)";
  }
  std::string refused;
  if (sources_.refused_total() > 0) {
    std::size_t n = 0;
    for (const auto& src : sources_.sources()) n += src.refused > 0 ? 1 : 0;
    refused = "; refused " + std::to_string(sources_.refused_total()) + " sample(s) from " +
              std::to_string(n) + " source(s), listed in its " + std::string(kSourcesRecord) +
              " record";
  }
  std::fprintf(stderr, "recorder_node: %s; wrote %s (%s)%s.\n", reason.c_str(),
               writer_.path().c_str(), counts.c_str(), refused.c_str());
  return exit_code;
}

// Why the run is over, if it is; sets exit_code when that is a failure.
std::optional<std::string> Recorder::end_reason(Clock::time_point now, Clock::time_point last_data,
                                                bool any_data, int& exit_code) const {
  if (fahv::app::stop_requested()) return "stop signal";
  if (final_seen_) {
    if (all_writers_gone()) return "the plant's final state was recorded and every writer left";
    if (now - last_data >= grace_)
      return "the plant's final state was recorded and no data came for the grace period";
    return std::nullopt;
  }
  if (auto dropped = first_dropped()) {
    // The survivors flush what they hold (their own samples and what they
    // received from the lost peer) when they notice the loss, within their
    // peer timeout; record until they left or nothing came for a while.
    Clock::time_point since;
    {
      std::lock_guard lock(peer_mutex_);
      since = std::max(last_data, dropped_at_);
    }
    if (!all_writers_gone() && now - since < kSurvivorFlushWait) return std::nullopt;
    exit_code = app::kExitPeerLost;
    return "lockstep peer " + *dropped + " was lost (participant dropped) before the final state";
  }
  if (any_data && now - last_data >= grace_ && any_lockstep_peer_lost()) {
    exit_code = app::kExitPeerLost;
    return "a lockstep peer left before the final state and no data came for the grace period";
  }
  return std::nullopt;
}

bool Recorder::is_lockstep_node(const std::string& name) {
  return name == tr::node::plant || name == tr::node::reference || name == tr::node::controller;
}

std::uint16_t Recorder::schema_for(const std::string& ros_type) {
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
void Recorder::add_stream(const std::string& dds, const std::string& type, tr::QosProfile profile,
                          bool fahvsim, const std::string& ros_type,
                          std::optional<tr::TopicInfo> batch) {
  Stream s;
  if (batch) s.batch_type = std::string(batch->dds_type);
  s.dds_topic = dds;
  s.ros_topic = tr::ros_name_of(dds);
  s.type_name = type;
  s.profile = profile;
  s.fahvsim = fahvsim;
  s.plant_state = dds == tr::topic::plant_state.dds_name;
  s.clock = dds == tr::topic::clock.dds_name;
  if (fahvsim) s.step_offset = step_offset_of(ros_type);
  if (const auto t = tr::find_topic(dds); fahvsim && t) {
    // The topic the reader subscribes to, its publisher and its rescuer.
    s.feed = sources_.add_feed(
        {batch ? std::string(batch->ros_name) : s.ros_topic, std::string(t->publisher),
         batch ? std::string(tr::topic::rescuer_of(batch->dds_name)) : std::string(),
         s.step_offset.has_value()});
  }
  s.channel = writer_.add_channel(schema_for(ros_type), s.ros_topic, "cdr",
                                  {{"offered_qos_profiles", tr::offered_qos_profiles_yaml(profile)},
                                   {"topic_type_hash", type_hash_of(ros_type)}});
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

void Recorder::resolve_pending() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (auto w = discovery_.find(it->dds_topic)) {
      std::fprintf(stderr, "recorder_node: %s has type %s: recording it.\n", w->dds_topic.c_str(),
                   w->type_name.c_str());
      add_stream(w->dds_topic, w->type_name,
                 w->reliable ? tr::QosProfile::lockstep : tr::QosProfile::best_effort, false,
                 tr::ros_type_from_dds(w->type_name));
      it = pending_.erase(it);
      if (graph_) graph_->announce();
    } else {
      ++it;
    }
  }
}

bool Recorder::write(Item& item) {
  Stream& s = streams_[item.stream];
  if (!s.feed) {  // another program's topic (--topic): recorded as it comes
    write_one(s, item.sample.data, item.sample.reception_ns);
    return true;
  }
  const std::size_t source = admit(s, item.sample.writer);
  if (s.batch_type.empty())
    return check_one(s, source, std::move(item.sample.data), item.sample.reception_ns);
  std::vector<std::vector<std::byte>> samples;
  try {
    samples = tr::split_batch(s.batch_type, item.sample.data);
  } catch (const std::exception& e) {
    sources_.refuse_message(source, e.what());
    return false;
  }
  bool taken = false;
  for (auto& one : samples)
    taken = check_one(s, source, std::move(one), item.sample.reception_ns) || taken;
  return taken;
}

bool Recorder::check_one(Stream& s, std::size_t source, std::vector<std::byte>&& d,
                         std::int64_t reception_ns) {
  std::optional<std::uint64_t> step;
  if (s.step_offset) step = uint64_at(d, *s.step_offset);
  switch (sources_.check(source, step)) {
    case rec::Verdict::record:
      write_one(s, d, reception_ns);
      return true;
    case rec::Verdict::held:
      s.held.push_back({source, std::move(d), reception_ns});
      return true;
    case rec::Verdict::repeated:
      return true;  // a survivor's rescue: the run is still ending
    case rec::Verdict::refused:
      return false;
  }
  return false;
}

std::size_t Recorder::admit(Stream& s, const tr::Guid& writer) {
  if (auto known = sources_.find(*s.feed, tr::guid_text(writer));
      known && !sources_.sources()[*known].provisional)
    return *known;
  return sources_.admit(*s.feed, facts_of(discovery_.source(writer)));
}

// The writers matched since the last cycle, in match order: the first of a
// role on a feed is the flight's (as the nodes decide, transport/endpoint.cpp).
void Recorder::admit_new_writers() {
  for (Stream& s : streams_) {
    if (!s.feed || !s.reader) continue;
    for (const tr::Guid& g : s.reader->take_new_matches()) admit(s, g);
  }
}

// A feed's rescuer (node/rescue_feed.hpp) re-sends a lost publisher's last
// samples: they are held until this recorder has seen the publisher lost too
// (its lease expires here about when the survivor notices), then checked as
// any sample; at the end, what is still held was sent while the publisher was
// alive and is refused.
void Recorder::release_held(bool end_of_run) {
  std::vector<std::string> lost_names;
  bool names_read = false;
  for (Stream& s : streams_) {
    if (!s.feed) continue;
    const std::size_t feed = *s.feed;
    if (!sources_.is_publisher_lost(feed)) {
      bool lost = false;
      if (const auto prefix = sources_.publisher_participant(feed)) {
        std::lock_guard lock(peer_mutex_);
        lost = lost_prefixes_.count(*prefix) > 0;
      } else if (!s.held.empty()) {  // its publisher never matched: lost by name
        if (!names_read) lost_names = participant_.lost_peers();
        names_read = true;
        lost = std::find(lost_names.begin(), lost_names.end(), sources_.feed(feed).publisher) !=
               lost_names.end();
      }
      if (lost) sources_.publisher_lost(feed);
    }
    if (s.held.empty()) continue;
    if (sources_.is_publisher_lost(feed)) {
      std::vector<Stream::Held> held = std::move(s.held);
      s.held.clear();
      for (Stream::Held& h : held) check_one(s, h.source, std::move(h.data), h.reception_ns);
    } else if (end_of_run) {
      std::map<std::size_t, std::uint64_t> per_source;
      for (const Stream::Held& h : s.held) ++per_source[h.source];
      for (const auto& [source, n] : per_source) sources_.refuse_held(source, n);
      s.held.clear();
    }
  }
}

void Recorder::print_source_notes() {
  for (const std::string& note : sources_.take_notes())
    std::fprintf(stderr, "recorder_node: %s.\n", note.c_str());
}

void Recorder::write_one(Stream& s, const std::vector<std::byte>& d, std::int64_t reception_ns) {
  // Log time: the run's epoch plus the sample's own stamp, else plus the last
  // /clock, else the reception time (system clock).
  std::optional<std::uint64_t> t;
  if (s.fahvsim) t = rec::leading_stamp_ns(d);
  if (t && !epoch_ns_) {
    epoch_ns_ = wall_clock_ns() - std::min(*t, wall_clock_ns());
    add_time_base_record(writer_, *epoch_ns_);
  }
  if (t) *t += *epoch_ns_;
  if (t && s.clock) last_clock_ns_ = *t;
  if (!t && last_clock_ns_) t = last_clock_ns_;
  const std::uint64_t time =
      t.value_or(static_cast<std::uint64_t>(std::max<std::int64_t>(0, reception_ns)));
  writer_.write(s.channel, ++s.sequence, time, time, d);
  ++s.count;
  if (s.plant_state && rec::uint8_at(d, plant_status_offset_).value_or(0) != 0) final_seen_ = true;
}

bool Recorder::all_writers_gone() const {
  return std::all_of(streams_.begin(), streams_.end(), [](const Stream& s) {
    return !s.fahvsim || s.reader == nullptr || s.reader->matched_count() == 0;
  });
}

std::optional<std::string> Recorder::first_dropped() const {
  std::lock_guard lock(peer_mutex_);
  if (dropped_.empty()) return std::nullopt;
  return *dropped_.begin();
}

bool Recorder::any_lockstep_peer_lost() const {
  const auto lost = participant_.lost_peers();
  return std::any_of(lost.begin(), lost.end(),
                     [](const std::string& n) { return is_lockstep_node(n); });
}

}  // namespace fahv::recorder_node
