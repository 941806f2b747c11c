// The observable copy of a lockstep topic (transport::Lane): every sample the
// node sends its lockstep peer is also published here, on the default
// partition the recorder and ROS 2 tools read, but in batches: add() only
// buffers, flush() hands the batch to an asynchronous writer that packs it into
// a few datagrams. Observers then cost the loop a wake-up per batch instead of
// one per step, and they still get every sample, in order.
#pragma once

#include <chrono>
#include <cstddef>
#include <vector>

#include "fahv/transport/endpoint.hpp"

namespace fahv::lockstep {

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
      flush();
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

}  // namespace fahv::lockstep
