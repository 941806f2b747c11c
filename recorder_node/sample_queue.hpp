// The hand-over from Fast DDS listener threads to the recorder's main thread.
#pragma once

#include <cstddef>
#include <deque>
#include <mutex>
#include <utility>

#include "fahv/transport/raw_reader.hpp"

namespace fahv::recorder_node {

struct Item {
  std::size_t stream = 0;  // index into Recorder::streams_
  transport::RawSample sample;
};

// Listener threads push without waking anyone: the main thread takes
// everything at its own pace (see kDrainPeriod in recorder.cpp).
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

}  // namespace fahv::recorder_node
