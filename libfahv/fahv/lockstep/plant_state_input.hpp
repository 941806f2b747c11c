// The next plant state, as every node other than the plant reads it: exactly
// step `expected`, or a LockstepError naming what arrived instead.
#pragma once

#include <string>

#include "fahv/lockstep/message_conversion.hpp"
#include "fahv/lockstep/peer_guard.hpp"
#include "fahv/transport/topics.hpp"

namespace fahv::lockstep {

inline run::StateSample take_plant_state(const PeerGuard& guard,
                                         transport::Reader<fahv_msgs::msg::PlantState>& reader,
                                         std::uint64_t expected) {
  const auto x = from_message(guard.take(
      reader, [expected] { return "plant state for step " + std::to_string(expected); },
      transport::node::plant));
  if (x.step != expected) {
    throw LockstepError(guard.name() + ": expected the plant state of step " +
                            std::to_string(expected) + ", received step " + std::to_string(x.step),
                        app::kExitPeerLost);
  }
  return x;
}

}  // namespace fahv::lockstep
