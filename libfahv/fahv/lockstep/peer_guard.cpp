#include "fahv/lockstep/peer_guard.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

namespace fahv::lockstep {

PeerGuard::PeerGuard(transport::Participant& participant, std::vector<std::string> peers,
                     double peer_timeout_s)
    : participant_(participant),
      name_(participant.name()),
      peers_(std::move(peers)),
      timeout_s_(peer_timeout_s) {}

std::string PeerGuard::seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

void PeerGuard::check() const {
  if (!armed_) return;
  const auto lost = participant_.lost_peers();
  for (const auto& p : peers_) {
    if (std::find(lost.begin(), lost.end(), p) != lost.end()) {
      throw LockstepError(name_ + ": peer " + p +
                              " was lost (its participant left or its lease expired: crashed or "
                              "killed); stopping",
                          kExitPeer);
    }
  }
}

void PeerGuard::wait_matched(const std::vector<Need>& needs, double timeout_s) const {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  for (;;) {
    std::string missing;
    for (const auto& need : needs) {
      const auto matched = need.endpoint->matched_peers();
      std::string absent;
      for (const auto& p : need.peers) {
        if (std::find(matched.begin(), matched.end(), p) == matched.end()) {
          absent += (absent.empty() ? "" : ", ") + p;
        }
      }
      if (!absent.empty()) {
        missing += (missing.empty() ? "" : "; ") + std::string(need.endpoint->is_reader()
                                                                   ? "no publisher matched on "
                                                                   : "no subscriber matched on ") +
                   need.endpoint->topic_name() + " (missing: " + absent + ")";
      }
    }
    if (missing.empty()) return;
    if (transport::stop_requested()) {
      throw LockstepError(name_ + ": interrupted while waiting for peers", kExitInterrupted);
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      throw LockstepError(name_ + ": peers missing after " + seconds(timeout_s) + ": " + missing,
                          kExitPeer);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace fahv::lockstep
