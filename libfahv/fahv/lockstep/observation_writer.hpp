// What observers of a lockstep topic get (transport::Lane). Every sample a
// node sends its lockstep peers also goes, in bursts of at most one batch (64
// samples), to
//   * the batch feed (fahv_msgs/msg/*Batch on /fahv/_batch/...), one message
//     per burst, which the recorder reads and unpacks (and, for the reference,
//     the plant and the controller read: see reference_window.hpp);
//   * the per-step topic on the default partition (what ROS 2 tools see),
//     through an asynchronous writer that packs a burst into a few datagrams.
// A burst goes out when a batch is full or at flush(). A feed costs nothing
// while nobody is matched on it; observers get every sample from their match
// on, in order.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "fahv/transport/endpoint.hpp"

namespace fahv::lockstep {

/// How long feeds that go away with samples still buffered (a run that stops
/// early: signal, lost peer) wait for observers to acknowledge them.
inline constexpr std::chrono::milliseconds kLastFlushTimeout{500};

template <class Batch>
class ObserverFeeds {
 public:
  using Sample = typename transport::MessageTraits<Batch>::Sample;
  explicit ObserverFeeds(transport::Participant& participant)
      : batch_writer_(participant),
        per_step_(participant, transport::MessageTraits<Sample>::topic.dds_name,
                  transport::QosProfile::lookahead, transport::Lane::observable) {
    pending_.reserve(capacity());
  }
  ObserverFeeds(const ObserverFeeds&) = delete;
  ObserverFeeds& operator=(const ObserverFeeds&) = delete;
  /// Whatever is still buffered goes out (an error path included), best effort.
  ~ObserverFeeds() {
    try {
      finish(kLastFlushTimeout);  // an asynchronous writer still has to send it
    } catch (...) {               // the run is failing already; its own error is reported
    }
  }

  /// The batch feed, which the recorder must match before step 0.
  const transport::Endpoint& batch_endpoint() const { return batch_writer_; }
  /// The per-step copy on the default partition.
  const transport::Endpoint& per_step_endpoint() const { return per_step_; }
  static constexpr std::size_t capacity() {
    return std::tuple_size_v<std::remove_cvref_t<decltype(std::declval<Batch>().samples())>>;
  }

  void add(const Sample& sample) {
    if (batch_writer_.matched_count() > 0) batch_.samples()[count_++] = sample;
    if (per_step_.matched_count() > 0) pending_.push_back(sample);
    if (count_ == capacity() || pending_.size() == capacity()) flush();
  }
  void flush() {
    if (count_ > 0) {
      batch_.count(static_cast<std::uint32_t>(count_));
      batch_writer_.publish(batch_);
      count_ = 0;
    }
    for (const Sample& s : pending_) per_step_.publish(s);
    pending_.clear();
  }
  /// Flushes and waits until every observer acknowledged every sample.
  bool finish(std::chrono::milliseconds timeout) {
    flush();
    const bool batch_acked = batch_writer_.wait_for_acknowledgments(timeout);
    return per_step_.wait_for_acknowledgments(timeout) && batch_acked;
  }

 private:
  transport::Writer<Batch> batch_writer_;
  Batch batch_;
  std::size_t count_ = 0;
  transport::Writer<Sample> per_step_;
  std::vector<Sample> pending_;
};

}  // namespace fahv::lockstep
