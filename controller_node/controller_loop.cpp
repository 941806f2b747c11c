#include "controller_loop.hpp"

#include "fahv/lockstep/message_conversion.hpp"
#include "fahv/lockstep/observation_writer.hpp"
#include "fahv/lockstep/peer_guard.hpp"
#include "fahv/lockstep/plant_state_input.hpp"
#include "fahv/lockstep/reference_window.hpp"
#include "fahv/run/controller_process.hpp"
#include "fahv/transport/endpoint.hpp"
#include "fahv/transport/ros_graph.hpp"

namespace fahv::controller_node {

using namespace lockstep;

namespace tn = transport::node;

void run_controller_node(const NodeCommon& c) {
  const auto& cfg = c.config;
  run::ControllerProcess controller(cfg, c.gains);

  transport::Participant participant(c.domain_id, std::string(tn::controller));
  // u_k to the plant on the lockstep lane; observers (ROS 2 tools) and the
  // recorder get it in batches.
  transport::Writer<fahv_msgs::msg::Control> writer(participant, transport::Lane::lockstep);
  ObserverFeeds<fahv_msgs::msg::ControlBatch> observers(participant, cfg.loop.control_period_s);
  transport::Reader<fahv_msgs::msg::PlantState> state_reader(participant,
                                                             transport::Lane::lockstep);
  ReferenceWindow references(participant);  // r_k from the reference node's batch feed
  transport::RosGraphAnnouncer graph(participant, std::string(tn::controller));  // ros2 node list
  PeerGuard guard(participant, {std::string(tn::plant), std::string(tn::reference)},
                  cfg.loop.peer_timeout_s);
  guard.wait_matched({{&writer, {std::string(tn::plant)}},
                      {&observers.batch_endpoint(), c.extra_subscribers},
                      {&observers.monitor_endpoint(), c.observers},
                      {&state_reader, {std::string(tn::plant)}},
                      {&references.endpoint(), {std::string(tn::reference)}}},
                     cfg.loop.startup_timeout_s);

  std::uint64_t expected = 0;
  for (;;) {
    const run::StateSample x = take_plant_state(guard, state_reader, expected);
    if (x.status != run::PlantStatus::kRunning) break;
    const run::ReferenceSample& r = references.take(guard, x.step);
    run::ControlSample u;
    try {
      u = controller.compute(x, r);
    } catch (const std::exception& e) {
      // The same words and exit code as the in-process runner's "failed" run.
      throw LockstepError(
          std::string("controller_node: run failed: controller failed: ") + e.what(),
          app::kExitRunFailed);
    }
    const auto message = to_message(u);
    writer.publish(message);
    observers.add(message, x.step + 1 == cfg.loop.num_steps());
    ++expected;
  }
  guard.disarm();
  writer.wait_for_acknowledgments(std::chrono::seconds(2));
  observers.finish(std::chrono::seconds(2));
}

}  // namespace fahv::controller_node
