// What observers of a lockstep topic get (transport::Lane). Every sample a
// node sends its lockstep peers also goes, in bursts of at most one batch (64
// samples), to
//   * the batch feed (fahv_msgs/msg/*Batch on /fahv/_batch/...), one message
//     per burst, which the recorder reads and unpacks (and, for the reference,
//     the plant and the controller read: see reference_window.hpp);
//   * the per-step topic on the default partition (what ROS 2 tools see),
//     through an asynchronous writer that packs a burst into a few datagrams:
//     every sample, so a reader needs a history of at least 64 (or keep all)
//     to get them all;
//   * the monitor topic (/fahv/monitor/...): the samples at simulated times
//     k * kMonitorPeriodS (every 20th step at the 1 ms period) and the last
//     one, paced: at most kMonitorBurst per burst and bursts at least
//     kMonitorGap apart (wall clock), never a burst of the reference node's
//     look-ahead window at once. A reader with ROS 2's default QoS (reliable,
//     keep last 10) then gets every sample unless it stops taking them for
//     longer than 10 samples last (about 40 ms at 4500 steps/s).
// A burst goes out when a batch is full or at flush(). A feed costs nothing
// while nobody is matched on it; observers get every sample from their match
// on, in order (nodes started with --wait-for hold step 0 until the named
// observers have matched the monitor topics), as long as they keep up: each
// writer keeps its last 8192 samples (batch feed: 256 batches), so an
// observer that stops taking samples (paused, stopped, too slow) loses its
// oldest ones and never holds the loop (qos.hpp). The participant counts,
// per reader, the samples that left a writer's history before that reader
// acknowledged them (reader_losses.hpp, from the readers' ACKNACKs); finish()
// names every reader that missed some, on stderr ("slow observer: ..."),
// which fly.sh adds to the summary.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <string>
#include <thread>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "fahv/transport/endpoint.hpp"
#include "fahv/transport/topics.hpp"

namespace fahv::node {

/// How long feeds that go away with samples still buffered (a run that stops
/// early: signal, lost peer) wait for observers to acknowledge them.
inline constexpr std::chrono::milliseconds kLastFlushTimeout{500};

/// Simulated time between two monitor samples [s] (50 Hz of simulated time).
inline constexpr double kMonitorPeriodS = 0.02;
/// At most this many monitor samples go out in one burst (a fifth of the
/// depth of ROS 2's default reader history, 10) ...
inline constexpr std::size_t kMonitorBurst = 2;
/// ... and bursts are at least this far apart (at most 400 samples/s).
inline constexpr std::chrono::milliseconds kMonitorGap{5};
/// Past this backlog (a loop faster than the pace) samples go out unpaced.
inline constexpr std::size_t kMonitorBacklog = 1024;

/// Steps between two monitor samples for a control period [s] (at least 1).
inline std::uint64_t monitor_every(double control_period_s) {
  const double n = kMonitorPeriodS / control_period_s;
  return n < 1.5 ? 1 : static_cast<std::uint64_t>(n + 0.5);
}

template <class Batch>
class ObserverFeeds {
 public:
  using Sample = typename transport::MessageTraits<Batch>::Sample;
  ObserverFeeds(transport::Participant& participant, double control_period_s)
      : batch_writer_(participant),
        per_step_(participant, transport::MessageTraits<Sample>::topic.dds_name,
                  transport::QosProfile::lookahead, transport::Lane::observable),
        monitor_(participant,
                 transport::topic::monitor_of(transport::MessageTraits<Sample>::topic.dds_name)
                     ->dds_name,
                 transport::QosProfile::lookahead, transport::Lane::observable),
        monitor_every_(monitor_every(control_period_s)),
        participant_(participant.core()) {
    pending_.reserve(capacity());
    batch_writer_.track_reader_losses();
    per_step_.track_reader_losses();
    monitor_.track_reader_losses();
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
  /// The monitor topic (what --wait-for observers must match before step 0).
  const transport::Endpoint& monitor_endpoint() const { return monitor_; }
  static constexpr std::size_t capacity() {
    return std::tuple_size_v<std::remove_cvref_t<decltype(std::declval<Batch>().samples())>>;
  }

  /// `last`: the run's last sample of this feed (always on the monitor topic).
  void add(const Sample& sample, bool last = false) {
    if (batch_writer_.matched_count() > 0) batch_.samples()[count_++] = sample;
    if (per_step_.matched_count() > 0) pending_.push_back(sample);
    if ((last || sample.step() % monitor_every_ == 0) && monitor_.matched_count() > 0)
      monitor_queue_.push_back(sample);
    if (count_ == capacity() || pending_.size() == capacity()) {
      flush();
    } else if (monitor_queue_.size() >= kMonitorBurst) {
      flush_monitor(false);
    }
  }
  void flush() {
    if (count_ > 0) {
      batch_.count(static_cast<std::uint32_t>(count_));
      batch_writer_.publish(batch_);
      count_ = 0;
    }
    for (const Sample& s : pending_) per_step_.publish(s);
    pending_.clear();
    flush_monitor(false);
  }
  /// Flushes (the monitor backlog in paced bursts) and waits until every
  /// observer acknowledged every sample.
  bool finish(std::chrono::milliseconds timeout) {
    flush();
    while (!monitor_queue_.empty()) {
      std::this_thread::sleep_until(last_monitor_ + kMonitorGap);
      flush_monitor(true);
    }
    // Named before the waits below: a node held past its teardown grace by
    // a stalled reader (or by Fast DDS) still names it.
    if (!reported_) {
      reported_ = true;
      report_slow_readers();
    }
    const bool batch_acked = batch_writer_.wait_for_acknowledgments(timeout);
    const bool monitor_acked = monitor_.wait_for_acknowledgments(timeout);
    return per_step_.wait_for_acknowledgments(timeout) && batch_acked && monitor_acked;
  }

  /// Every reader of the three feeds that missed samples, one line each.
  std::vector<std::string> slow_readers() {
    std::vector<std::string> out;
    describe_losses(batch_writer_, out);
    describe_losses(per_step_, out);
    describe_losses(monitor_, out);
    return out;
  }

 private:
  transport::Writer<Batch> batch_writer_;
  Batch batch_;
  std::size_t count_ = 0;
  transport::Writer<Sample> per_step_;
  std::vector<Sample> pending_;
  // Publishes the next burst of the monitor backlog unless the last burst
  // went out less than kMonitorGap ago (`force`: regardless).
  void flush_monitor(bool force) {
    if (monitor_queue_.empty()) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_monitor_ < kMonitorGap && monitor_queue_.size() < kMonitorBacklog)
      return;
    for (std::size_t i = 0; i < kMonitorBurst && !monitor_queue_.empty(); ++i) {
      monitor_.publish(monitor_queue_.front());
      monitor_queue_.pop_front();
    }
    last_monitor_ = now;
  }

  template <class W>
  void describe_losses(W& writer, std::vector<std::string>& out) {
    for (const transport::ReaderLoss& l : writer.reader_losses(false)) {
      if (l.missed == 0) continue;
      out.push_back(transport::describe_reader(*participant_, l.reader) + " on " +
                    writer.dds_topic_name() + " missed " + std::to_string(l.missed) + " of " +
                    std::to_string(l.owed) + " samples (they left the writer's history before it " +
                    "acknowledged them)");
    }
  }
  void report_slow_readers() {
    for (const std::string& line : slow_readers())
      std::fprintf(stderr, "%s: slow observer: %s\n", participant_->name().c_str(), line.c_str());
  }

  transport::Writer<Sample> monitor_;
  std::uint64_t monitor_every_;
  std::deque<Sample> monitor_queue_;
  std::chrono::steady_clock::time_point last_monitor_{};
  std::shared_ptr<transport::detail::ParticipantCore> participant_;
  bool reported_ = false;
};

}  // namespace fahv::node
