// A node's watchdog: nothing in a flight may hang. One thread per process
// watches two things:
//   * progress: once armed, a loop that does not call beat() for longer than
//     the stall timeout ends the process: "<node>: watchdog: no progress for
//     X s (last: <what>); stopping the flight" on stderr, exit kExitPeerLost;
//   * teardown: after begin_teardown(code, message), the process must end
//     within the grace period. Deleting DDS entities can block inside Fast DDS
//     (a writer-deletion race in Debian's 2.9, eProsima/Fast-DDS PR #4076), so
//     results are written before teardown begins, and past the grace period
//     the process exits with `code` without waiting for the library (printing
//     `message` first when the program has not printed it yet).
// The watchdog never touches the loop's state; on its own thread it only
// reads atomics and calls std::_Exit.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

namespace fahv::app {

/// After a failure (a lost peer, an intruder, a signal) the flight is over
/// and only the last partial batches are still worth sending: a shorter grace.
inline constexpr std::chrono::milliseconds kFailureTeardownGrace{1500};

class Watchdog {
 public:
  Watchdog(std::string program, std::chrono::milliseconds stall_timeout,
           std::chrono::milliseconds teardown_grace);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  /// Starts the progress watch (after start-up, which has its own timeout).
  /// Until first_sample() or `first_sample_allowance` has passed, a stall is
  /// not reported: the peers may still be waiting for their own observers
  /// (--wait-for), so the first sample of the flight can come late.
  void arm(std::chrono::milliseconds first_sample_allowance = {}) noexcept;
  /// The first sample from a peer arrived: the stall watch applies from now.
  void first_sample() noexcept { allowance_until_ns_.store(0, std::memory_order_relaxed); }
  /// Progress; `what` (a string literal) says what the loop did last.
  void beat(std::uint64_t step, const char* what = "step") noexcept {
    step_.store(step, std::memory_order_relaxed);
    what_.store(what, std::memory_order_relaxed);
    last_beat_ns_.store(now_ns(), std::memory_order_relaxed);
  }
  /// The loop is over: stop the progress watch; the process must end within
  /// the grace period, else it exits with `exit_code` (after printing
  /// `message` unless message_printed() was called).
  void begin_teardown(int exit_code, std::string message = {});
  /// As begin_teardown, with the grace min(teardown grace, kFailureTeardownGrace).
  void begin_failure_teardown(int exit_code, std::string message);

  /// The active watchdog of this process (the last one constructed), or null.
  static Watchdog* active() noexcept;
  /// The program printed its final message itself.
  static void message_printed() noexcept;

 private:
  void begin(int exit_code, std::string message, std::chrono::milliseconds grace);
  static std::int64_t now_ns() noexcept;
  void run();

  std::string program_;
  std::chrono::milliseconds stall_timeout_;
  std::chrono::milliseconds grace_;
  std::atomic<bool> armed_{false};
  std::atomic<std::int64_t> last_beat_ns_{0};
  std::atomic<std::int64_t> allowance_until_ns_{0};  // no stall report before this
  std::atomic<std::uint64_t> step_{0};
  std::atomic<const char*> what_{"start-up"};
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  bool teardown_ = false;
  std::int64_t teardown_deadline_ns_ = 0;
  int exit_code_ = 0;
  std::string message_;
  std::thread thread_;
};

}  // namespace fahv::app
