// What observers of a lockstep topic get (transport::Lane). Every sample the
// node sends its lockstep peer also goes to
//   ObservationWriter: the per-step topic on the default partition (ROS 2
//     tools): add() buffers, a flush hands the batch to an asynchronous writer
//     that packs it into a few datagrams;
//   BatchWriter: the batch topic (fahv_msgs/msg/*Batch, 64 samples per
//     message) that the recorder reads and unpacks: one write per 64 steps.
// Either costs nothing while nobody is matched, and observers get every sample
// from their match on, in order.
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

/// How long a writer that goes away with samples still buffered (a run that
/// stops early: signal, lost peer) waits for observers to acknowledge them.
inline constexpr std::chrono::milliseconds kLastFlushTimeout{500};

template <class T>
class ObservationWriter {
 public:
  /// Publishes a batch every `batch` samples (and on flush()).
  ObservationWriter(transport::Participant& participant, std::size_t batch)
      : writer_(participant, transport::MessageTraits<T>::topic.dds_name, transport::QosProfile::lookahead,
                transport::Lane::observable),
        batch_(batch == 0 ? 1 : batch) {
    buffer_.reserve(batch_);
  }
  ObservationWriter(const ObservationWriter&) = delete;
  ObservationWriter& operator=(const ObservationWriter&) = delete;
  /// Whatever is still buffered goes out (an error path included), best effort.
  ~ObservationWriter() {
    try {
      finish(kLastFlushTimeout);  // an asynchronous writer still has to send it
    } catch (...) {  // the run is failing already; its own error is reported
    }
  }

  const transport::Endpoint& endpoint() const { return writer_; }

  /// Buffers `sample` (nothing when no observer is matched: the lane is
  /// volatile, a late observer gets samples from its match on).
  void add(const T& sample) {
    if (writer_.matched_count() == 0) return;
    buffer_.push_back(sample);
    if (buffer_.size() >= batch_) flush();
  }
  void flush() {
    for (const T& s : buffer_) writer_.publish(s);
    buffer_.clear();
  }
  /// Flushes and waits until every observer acknowledged every sample.
  bool finish(std::chrono::milliseconds timeout) {
    flush();
    return writer_.wait_for_acknowledgments(timeout);
  }

 private:
  transport::Writer<T> writer_;
  std::size_t batch_;
  std::vector<T> buffer_;
};

template <class Batch>
class BatchWriter {
 public:
  using Sample = typename transport::MessageTraits<Batch>::Sample;

  explicit BatchWriter(transport::Participant& participant) : writer_(participant) {}
  BatchWriter(const BatchWriter&) = delete;
  BatchWriter& operator=(const BatchWriter&) = delete;
  ~BatchWriter() {
    try {
      finish(kLastFlushTimeout);  // an asynchronous writer still has to send it
    } catch (...) {  // the run is failing already; its own error is reported
    }
  }

  const transport::Endpoint& endpoint() const { return writer_; }
  static constexpr std::size_t capacity() {
    return std::tuple_size_v<std::remove_cvref_t<decltype(std::declval<Batch>().samples())>>;
  }

  void add(const Sample& sample) {
    if (writer_.matched_count() == 0) return;
    batch_.samples()[count_] = sample;
    if (++count_ == capacity()) flush();
  }
  void flush() {
    if (count_ == 0) return;
    batch_.count(static_cast<std::uint32_t>(count_));
    writer_.publish(batch_);
    count_ = 0;
  }
  bool finish(std::chrono::milliseconds timeout) {
    flush();
    return writer_.wait_for_acknowledgments(timeout);
  }

 private:
  transport::Writer<Batch> writer_;
  Batch batch_;
  std::size_t count_ = 0;
};

}  // namespace fahv::lockstep
