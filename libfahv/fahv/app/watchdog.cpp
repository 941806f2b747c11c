#include "fahv/app/watchdog.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "fahv/app/exit_codes.hpp"

namespace fahv::app {
namespace {
std::atomic<Watchdog*> g_active{nullptr};
std::atomic<bool> g_message_printed{false};
constexpr auto kPoll = std::chrono::milliseconds(20);
}  // namespace

Watchdog::Watchdog(std::string program, std::chrono::milliseconds stall_timeout,
                   std::chrono::milliseconds teardown_grace)
    : program_(std::move(program)), stall_timeout_(stall_timeout), grace_(teardown_grace) {
  last_beat_ns_.store(now_ns());
  thread_ = std::thread([this] { run(); });
  g_active.store(this);
}

Watchdog::~Watchdog() {
  Watchdog* self = this;
  g_active.compare_exchange_strong(self, nullptr);
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

Watchdog* Watchdog::active() noexcept {
  return g_active.load();
}
void Watchdog::message_printed() noexcept {
  g_message_printed.store(true);
}

std::int64_t Watchdog::now_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void Watchdog::arm(std::chrono::milliseconds first_sample_allowance) noexcept {
  last_beat_ns_.store(now_ns());
  allowance_until_ns_.store(now_ns() + std::chrono::nanoseconds(first_sample_allowance).count());
  armed_.store(true);
}

void Watchdog::begin_teardown(int exit_code, std::string message) {
  begin(exit_code, std::move(message), grace_);
}

void Watchdog::begin_failure_teardown(int exit_code, std::string message) {
  begin(exit_code, std::move(message), std::min(grace_, kFailureTeardownGrace));
}

void Watchdog::begin(int exit_code, std::string message, std::chrono::milliseconds grace) {
  armed_.store(false);
  std::lock_guard lock(mutex_);
  if (teardown_) return;  // the first reason stays
  teardown_ = true;
  teardown_deadline_ns_ = now_ns() + std::chrono::nanoseconds(grace).count();
  exit_code_ = exit_code;
  message_ = std::move(message);
}

void Watchdog::run() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    cv_.wait_for(lock, kPoll);
    if (stop_) break;
    const std::int64_t now = now_ns();
    if (teardown_ && now >= teardown_deadline_ns_) {
      if (!message_.empty() && !g_message_printed.load()) {
        std::fprintf(stderr, "%s\n", message_.c_str());
      }
      std::fprintf(stderr,
                   "%s: shutdown of the DDS entities took longer than its grace: exiting "
                   "without waiting for Fast DDS (exit code %d)\n",
                   program_.c_str(), exit_code_);
      std::fflush(nullptr);
      std::_Exit(exit_code_);
    }
    if (armed_.load() && !teardown_ && now >= allowance_until_ns_.load()) {
      const std::int64_t idle = now - last_beat_ns_.load(std::memory_order_relaxed);
      if (idle > std::chrono::nanoseconds(stall_timeout_).count()) {
        std::fprintf(stderr,
                     "%s: watchdog: no progress for %.1f s (last: %s %llu); stalled, stopping the "
                     "flight\n",
                     program_.c_str(), static_cast<double>(idle) / 1e9,
                     what_.load(std::memory_order_relaxed),
                     static_cast<unsigned long long>(step_.load(std::memory_order_relaxed)));
        std::fflush(nullptr);
        std::_Exit(kExitPeerLost);
      }
    }
  }
}

}  // namespace fahv::app
