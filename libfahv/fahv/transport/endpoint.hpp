#pragma once
// Typed endpoints on a Participant: Writer<T> publishes synchronously; Reader<T>
// has a listener that only moves every available sample into a thread-safe
// queue, which the node's loop drains with wait_take / try_take (the loop owns
// all state; no user code runs on Fast DDS threads).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "fahv/app/signals.hpp"
#include "fahv/transport/messages.hpp"
#include "fahv/transport/participant.hpp"
#include "fahv/transport/qos.hpp"
#include "fahv/transport/reader_losses.hpp"
#include "fahv/transport/topics.hpp"

namespace fahv::transport {

namespace detail {

// Remote endpoints matched with one local endpoint (by GUID), kept by its listener.
class MatchSet {
 public:
  void update(const eprosima::fastrtps::rtps::GUID_t& remote, int current_count_change);
  std::size_t count() const;
  std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> participants() const;
  // The matched participants, in the order they first matched (earliest first).
  std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> participants_by_age() const;
  std::vector<eprosima::fastrtps::rtps::GUID_t> remotes() const;

 private:
  mutable std::mutex mutex_;
  std::set<eprosima::fastrtps::rtps::GUID_t> remotes_;
  std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> first_seen_;
};

class EndpointCore {
 public:
  EndpointCore(std::shared_ptr<ParticipantCore> participant, std::string topic_name, bool is_reader,
               bool exclusive = false);
  virtual ~EndpointCore() = default;
  EndpointCore(const EndpointCore&) = delete;
  EndpointCore& operator=(const EndpointCore&) = delete;

  const std::string& topic_name() const { return topic_name_; }
  bool is_reader() const { return is_reader_; }
  std::size_t matched_count() const { return matches_.count(); }
  std::vector<std::string> matched_peers() const;
  ParticipantCore& participant() const { return *participant_; }
  // Called by the listener on every match change: with an exclusive endpoint,
  // a second remote participant matched is reported as an intruder.
  void on_match(const eprosima::fastrtps::rtps::GUID_t& remote, int current_count_change);

 protected:
  std::shared_ptr<ParticipantCore> participant_;  // outlives the DDS entity
  std::string topic_name_;
  bool is_reader_;
  bool exclusive_;  // one remote participant only (single publisher / lockstep-lane reader)
  MatchSet matches_;
};

class WriterCore final : public EndpointCore {
 public:
  WriterCore(std::shared_ptr<ParticipantCore> participant, std::string_view topic_name,
             std::string_view type_name, QosProfile profile, Lane lane = Lane::observable);
  ~WriterCore() override;
  // Throws std::runtime_error naming the topic on failure (e.g. timeout of a full KEEP_ALL
  // history).
  void write(void* sample);
  // Blocks until every matched reliable reader acknowledged every sample; false on timeout.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout);

  // Per-reader losses of a KEEP_LAST writer (reader_losses.hpp): from the
  // call on, the participant counts them from this writer's ACKNACKs.
  void track_reader_losses();
  // `at_end`: after the last flush, unacknowledged samples count as missed.
  std::vector<ReaderLoss> reader_losses(bool at_end) const;

 private:
  class Listener;
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  Lane lane_;
  std::atomic<std::int64_t> written_{0};  // samples written (the last sequence number)
  bool tracking_ = false;
};

class ReaderCore final : public EndpointCore {
 public:
  // `on_data` runs on a Fast DDS thread with the reader that has data.
  ReaderCore(std::shared_ptr<ParticipantCore> participant, std::string_view topic_name,
             std::string_view type_name, QosProfile profile,
             std::function<void(eprosima::fastdds::dds::DataReader&)> on_data,
             Lane lane = Lane::observable, bool exclusive = false);
  ~ReaderCore() override;

 private:
  class Listener;
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  Lane lane_;
};

}  // namespace detail

// "participant (host h, pid p), reader 00.00.12.04": who a reader of this
// participant's writers is, from its GUID (a Fast DDS participant that is not
// a fahvsim node also gets the low 16 bits of the process id its GUID
// prefix carries).
std::string describe_reader(const detail::ParticipantCore& participant, const ReaderGuid& reader);

// What wait_for_peers needs of an endpoint.
class Endpoint {
 public:
  virtual ~Endpoint() = default;
  const std::string& topic_name() const { return core().topic_name(); }
  // The DDS name it really uses: topic_name(), or its name in the flight's
  // namespace with --namespaced (for messages).
  std::string dds_topic_name() const {
    return core().participant().flight_topic_name(core().topic_name());
  }
  bool is_reader() const { return core().is_reader(); }
  // Number of matched remote writers (reader) / readers (writer).
  std::size_t matched_count() const { return core().matched_count(); }
  // Participant (node) names of the matched remote endpoints, sorted.
  std::vector<std::string> matched_peers() const { return core().matched_peers(); }
  // Nodes this endpoint expects to match (for error messages). A reader of a
  // fahvsim topic expects the topic's publisher by default.
  const std::vector<std::string>& expected_peers() const { return expected_peers_; }
  void set_expected_peers(std::vector<std::string> peers) { expected_peers_ = std::move(peers); }

 protected:
  virtual const detail::EndpointCore& core() const = 0;
  std::vector<std::string> expected_peers_;
};

template <class T, class PubSubType = typename MessageTraits<T>::PubSubType>
class Writer final : public Endpoint {
 public:
  // A writer on the fahvsim topic of T (MessageTraits<T>::topic), on `lane`.
  explicit Writer(Participant& participant, Lane lane = Lane::observable)
      : Writer(participant, MessageTraits<T>::topic.dds_name, MessageTraits<T>::topic.qos, lane) {}
  // A writer on any DDS topic name, with the given QoS profile.
  Writer(Participant& participant, std::string_view dds_topic_name, QosProfile profile,
         Lane lane = Lane::observable)
      : core_(std::make_unique<detail::WriterCore>(participant.core(), dds_topic_name,
                                                   PubSubType().getName(), profile, lane)) {}

  // Publishes synchronously; throws std::runtime_error naming the topic on failure.
  void publish(const T& sample) { core_->write(const_cast<T*>(&sample)); }
  // Waits until every matched reader acknowledged every published sample (call
  // before the writer goes away at the end of a run); false on timeout.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return core_->wait_for_acknowledgments(timeout);
  }
  // Which reader missed what (observable lane, reader_losses.hpp).
  void track_reader_losses() { core_->track_reader_losses(); }
  std::vector<ReaderLoss> reader_losses(bool at_end) const { return core_->reader_losses(at_end); }

 private:
  const detail::EndpointCore& core() const override { return *core_; }
  std::unique_ptr<detail::WriterCore> core_;
};

template <class T, class PubSubType = typename MessageTraits<T>::PubSubType>
class Reader final : public Endpoint {
 public:
  using Clock = std::chrono::steady_clock;

  // A reader of the fahvsim topic of T: that topic has one publisher (its
  // node), so a second remote publisher is reported as an intruder
  // (ParticipantCore::report_intruder).
  explicit Reader(Participant& participant, Lane lane = Lane::observable)
      : Reader(participant, MessageTraits<T>::topic.dds_name, MessageTraits<T>::topic.qos, lane,
               true) {
    expected_peers_ = {std::string(MessageTraits<T>::topic.publisher)};
  }
  Reader(Participant& participant, std::string_view dds_topic_name, QosProfile profile,
         Lane lane = Lane::observable, bool exclusive = false)
      : queue_(std::make_unique<Queue>()) {
    Queue* q = queue_.get();
    core_ = std::make_unique<detail::ReaderCore>(
        participant.core(), dds_topic_name, PubSubType().getName(), profile,
        [q](eprosima::fastdds::dds::DataReader& r) { q->take_all(r); }, lane, exclusive);
  }
  ~Reader() override { core_.reset(); }  // stop the listener before the queue goes
  Reader(Reader&&) noexcept = default;
  Reader& operator=(Reader&& other) noexcept {
    core_.reset();  // old listener first, then its queue
    queue_ = std::move(other.queue_);
    core_ = std::move(other.core_);
    expected_peers_ = std::move(other.expected_peers_);
    return *this;
  }

  // Pops the oldest sample; false if none arrived before `deadline` or when
  // stop_requested() became true (checked every 50 ms).
  bool wait_take(T& out, Clock::time_point deadline) {
    std::unique_lock lock(queue_->mutex);
    while (queue_->samples.empty()) {
      if (app::stop_requested() || Clock::now() >= deadline) return false;
      queue_->cv.wait_until(lock, std::min(deadline, Clock::now() + std::chrono::milliseconds(50)));
    }
    out = std::move(queue_->samples.front());
    queue_->samples.pop_front();
    return true;
  }
  bool wait_take(T& out, Clock::duration timeout) { return wait_take(out, Clock::now() + timeout); }
  bool try_take(T& out) {
    std::lock_guard lock(queue_->mutex);
    if (queue_->samples.empty()) return false;
    out = std::move(queue_->samples.front());
    queue_->samples.pop_front();
    return true;
  }

 private:
  struct Queue {
    std::mutex mutex;
    std::condition_variable cv;
    std::deque<T> samples;
    T scratch;  // only touched by the listener thread

    void take_all(eprosima::fastdds::dds::DataReader& reader) {
      eprosima::fastdds::dds::SampleInfo info;
      bool any = false;
      {
        std::lock_guard lock(mutex);
        while (reader.take_next_sample(&scratch, &info) == ReturnCode_t::RETCODE_OK) {
          if (info.valid_data) {
            samples.push_back(scratch);
            any = true;
          }
        }
      }
      if (any) cv.notify_one();
    }
  };

  const detail::EndpointCore& core() const override { return *core_; }
  std::unique_ptr<Queue> queue_;
  std::unique_ptr<detail::ReaderCore> core_;
};

// Who must be matched on an endpoint before a run starts.
struct PeerNeed {
  const Endpoint* endpoint;
  std::vector<std::string> peers;  ///< nodes that must all be matched (none: nothing needed)
  bool any_one = false;            ///< instead: at least one match, whoever it is
};

// The one start-up wait: blocks until every need is met. Returns true when
// they are, false when stop_requested() became true first; throws
// std::runtime_error after `timeout` naming, per topic, who is missing, e.g.
// "controller_node: peers missing after 20 s: no publisher matched on
// rt/fahv/reference (missing: reference_node)". An any_one need that has no
// match names the endpoint's expected_peers().
bool wait_for_peers(std::string_view node_name, const std::vector<PeerNeed>& needs,
                    std::chrono::milliseconds timeout);
// Every endpoint matched by at least one peer (any_one needs).
bool wait_for_peers(std::string_view node_name,
                    std::initializer_list<std::reference_wrapper<const Endpoint>> endpoints,
                    std::chrono::milliseconds timeout);

}  // namespace fahv::transport
