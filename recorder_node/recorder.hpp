// The recorder: one MCAP channel per topic, fed from Fast DDS readers through
// a SampleQueue, and the decision when a run is over (see main.cpp).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fahv/recording/mcap_writer.hpp"
#include "fahv/recording/source_check.hpp"
#include "fahv/transport/participant.hpp"
#include "fahv/transport/raw_reader.hpp"
#include "fahv/transport/ros_graph.hpp"
#include "fahv/transport/topics.hpp"
#include "sample_queue.hpp"

namespace fahv::recorder_node {

struct RecorderOptions {
  int domain = 0;
  std::string out;  // the MCAP file
  recording::McapWriterOptions mcap;
  double grace_s = 1.0;
  double flush_period_s = 0.5;
  transport::ParticipantOptions participant;  // flight id, namespace, network
  bool bag_metadata = false;  // write metadata.yaml beside the file (a rosbag2 bag folder)
  // The flight's last step (loop.horizon_s / loop.control_period_s): samples
  // with a higher step are refused. Default: the most any configuration allows.
  std::uint64_t last_step = kMaxFlightSteps;
  // The reference node's look-ahead (2 clock periods, in steps): how far a
  // feed may run ahead of the others, plus a few batches.
  std::uint64_t lookahead_steps = kDefaultLookaheadSteps;

  static constexpr std::uint64_t kMaxFlightSteps = 100'000'000;  // flight::kMaxSteps
  static constexpr std::uint64_t kDefaultLookaheadSteps = 10'000;
};

class Recorder {
 public:
  /// Creates the file (throws recording::McapError with the errno when it
  /// cannot), joins the domain and subscribes to every fahvsim topic.
  explicit Recorder(const RecorderOptions& options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// NAME or NAME=TYPE (TYPE as DDS "pkg::msg::dds_::T_" or ROS "pkg/msg/T").
  void add_topic_argument(const std::string& arg);

  /// Records until the run ends; finalizes the file. Returns the exit code
  /// (kExitOk, or kExitPeerLost when a lockstep node was lost first).
  int run();

 private:
  using Clock = std::chrono::steady_clock;

  struct Stream {
    std::string dds_topic;
    std::string ros_topic;
    std::string type_name;  // DDS type name
    transport::QosProfile profile = transport::QosProfile::lockstep;
    bool fahvsim = false;  // stamped fahvsim type (first field builtin_interfaces/Time)
    bool plant_state = false;
    bool clock = false;
    std::string batch_type;  // non-empty: the reader gets batches of this DDS type
    std::uint16_t channel = 0;
    std::uint32_t sequence = 0;
    std::uint64_t count = 0;
    /// Where the sample's step number is (fahvsim types with a step): each
    /// step is recorded once, the first time, in order; a survivor's rescue
    /// of a lost peer's samples (lockstep/rescue_feed.hpp) overlaps what the
    /// peer sent itself.
    std::optional<std::size_t> step_offset;
    /// Its feed in sources_ (fahvsim topics): whose samples are recorded.
    std::optional<std::size_t> feed;
    struct Held {
      std::size_t source;
      std::vector<std::byte> data;
      std::int64_t reception_ns;
    };
    std::vector<Held> held;  ///< a rescuer's samples until the publisher is lost
    std::unique_ptr<transport::RawReader> reader;
  };

  struct PendingTopic {
    std::string dds_topic;
  };

  static bool is_lockstep_node(const std::string& name);
  std::uint16_t schema_for(const std::string& ros_type);
  void add_stream(const std::string& dds, const std::string& type, transport::QosProfile profile,
                  bool fahvsim, const std::string& ros_type,
                  std::optional<transport::TopicInfo> batch = std::nullopt);
  void resolve_pending();
  /// Writes (or holds) what `item` brings; false if all of it was refused.
  bool write(Item& item);
  bool check_one(Stream& s, std::size_t source, std::vector<std::byte>&& d,
                 std::int64_t reception_ns);
  void write_one(Stream& s, const std::vector<std::byte>& d, std::int64_t reception_ns);
  void admit_new_writers();
  std::size_t admit(Stream& s, const transport::Guid& writer);
  void release_held(bool end_of_run);
  void print_source_notes();
  std::optional<std::string> end_reason(Clock::time_point now, Clock::time_point last_data,
                                        bool any_data, int& exit_code) const;
  bool all_writers_gone() const;
  std::optional<std::string> first_dropped() const;
  bool any_lockstep_peer_lost() const;

  recording::McapWriter writer_;  // destroyed last: closes the file even after an exception
  transport::Participant participant_;
  transport::WriterDiscovery discovery_;
  SampleQueue queue_;
  std::vector<Stream> streams_;  // readers are destroyed before the queue
  std::vector<PendingTopic> pending_;
  recording::SourceCheck sources_;  // which writers' samples are recorded
  std::map<std::string, std::uint16_t> schemas_;
  std::size_t plant_status_offset_;  // PlantState.status in the CDR body, from the .msg
  std::optional<std::uint64_t> last_clock_ns_;
  // MCAP log time = epoch_ns_ + simulated time: the wall clock at the first
  // stamped sample minus its stamp (bag_files.hpp).
  std::optional<std::uint64_t> epoch_ns_;
  bool bag_metadata_ = false;
  std::unique_ptr<transport::RosGraphAnnouncer> graph_;  // ros2 node list shows recorder_node
  bool final_seen_ = false;
  Clock::duration grace_;
  Clock::duration flush_period_;
  mutable std::mutex peer_mutex_;
  std::set<std::string> dropped_;
  std::set<std::string> lost_prefixes_;  ///< GUID prefixes of flight peers removed or dropped
  Clock::time_point dropped_at_{};       ///< when the first lockstep peer was dropped
};

}  // namespace fahv::recorder_node
