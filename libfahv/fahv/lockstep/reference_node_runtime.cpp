#include "fahv/lockstep/message_conversion.hpp"
#include "fahv/lockstep/node_runtimes.hpp"
#include "fahv/lockstep/plant_state_input.hpp"
#include "fahv/transport/endpoint.hpp"

namespace fahv::lockstep {

namespace tn = transport::node;

void run_reference_node(const NodeCommon& c) {
  const auto& cfg = c.config;
  reference::ReferenceGenerator generator(
      reference::ReferenceModel{c.gains.x_trim, c.gains.u_trim, c.gains.Am, c.gains.Bm},
      cfg.reference, c.nominal, cfg.loop.control_period_s);
  const std::uint64_t last_step = cfg.loop.num_steps();

  transport::Participant participant(c.domain_id, std::string(tn::reference));
  transport::Writer<fahv_msgs::msg::Reference> writer(participant);
  transport::Reader<fahv_msgs::msg::PlantState> state_reader(participant);
  std::vector<std::string> readers = {std::string(tn::plant), std::string(tn::controller)};
  readers.insert(readers.end(), c.extra_subscribers.begin(), c.extra_subscribers.end());
  PeerGuard guard(participant, {std::string(tn::plant), std::string(tn::controller)},
                  cfg.loop.peer_timeout_s);
  guard.wait_matched({{&writer, readers}, {&state_reader, {std::string(tn::plant)}}},
                     cfg.loop.startup_timeout_s);

  // Step 0 now; step k+1 on receiving x_k (one step ahead of the plant).
  writer.publish(to_message(generator.sample()));
  std::uint64_t expected = 0;
  for (;;) {
    const loop::StateSample x = take_plant_state(guard, state_reader, expected);
    if (x.status != loop::PlantStatus::kRunning) break;
    if (x.step + 1 <= last_step) {
      generator.advance();
      writer.publish(to_message(generator.sample()));
    }
    ++expected;
  }
  guard.disarm();
  writer.wait_for_acknowledgments(std::chrono::seconds(2));
}

}  // namespace fahv::lockstep
