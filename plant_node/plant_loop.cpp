#include "plant_loop.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "fahv/lockstep/message_conversion.hpp"
#include "fahv/lockstep/observation_writer.hpp"
#include "fahv/lockstep/peer_guard.hpp"
#include "fahv/lockstep/reference_window.hpp"
#include "fahv/run/plant_process.hpp"
#include "fahv/run/trace.hpp"
#include "fahv/transport/endpoint.hpp"
#include "fahv/transport/ros_graph.hpp"

namespace fahv::plant_node {

using namespace lockstep;

namespace tn = transport::node;

run::RunSummary run_plant_node(const PlantNodeOptions& options) {
  const NodeCommon& c = options.common;
  const auto& cfg = c.config;
  run::PlantProcess plant(cfg, c.nominal, c.gains);
  std::optional<run::TraceWriter> trace;
  if (options.trace_file) trace.emplace(*options.trace_file);

  transport::Participant participant(c.domain_id, std::string(tn::plant));
  // x_k to the controller on the lockstep lane; observers (ROS 2 tools) and the
  // recorder get it in batches.
  transport::Writer<fahv_msgs::msg::PlantState> state_writer(participant,
                                                             transport::Lane::lockstep);
  ObserverFeeds<fahv_msgs::msg::PlantStateBatch> state_observers(participant,
                                                                 cfg.loop.control_period_s);
  transport::Writer<rosgraph_msgs::msg::Clock> clock_writer(participant);
  transport::Reader<fahv_msgs::msg::Control> control_reader(participant, transport::Lane::lockstep);
  // r_k for the summary and the trace, from the reference node's batch feed.
  ReferenceWindow references(participant);
  // ros2 node list shows plant_node with these readers and writers.
  transport::RosGraphAnnouncer graph(participant, std::string(tn::plant));

  // x_k goes to the controller; the reference node only needs /clock (it runs
  // ahead of the plant, paced by the ticks).
  auto with_extras = [&](std::vector<std::string> v) {
    v.insert(v.end(), c.extra_subscribers.begin(), c.extra_subscribers.end());
    return v;
  };
  PeerGuard guard(participant, {std::string(tn::reference), std::string(tn::controller)},
                  cfg.loop.peer_timeout_s);
  guard.wait_matched({{&state_writer, {std::string(tn::controller)}},
                      {&state_observers.batch_endpoint(), c.extra_subscribers},
                      {&state_observers.monitor_endpoint(), c.observers},
                      {&clock_writer, with_extras({std::string(tn::reference)})},
                      {&control_reader, {std::string(tn::controller)}},
                      {&references.endpoint(), {std::string(tn::reference)}}},
                     cfg.loop.startup_timeout_s);

  run::SummaryAccumulator acc(cfg.controller.name, reference::case_name(cfg.reference.which),
                              cfg.loop.control_period_s);
  acc.enable_metrics(run::make_flight_metrics(cfg, c.nominal, c.gains));
  const auto wall0 = std::chrono::steady_clock::now();
  const auto progress_every = static_cast<std::uint64_t>(
      std::max(1.0, std::round(cfg.loop.progress_interval_s / cfg.loop.control_period_s)));

  // /clock every clock_every() steps and at the last step (finished or aborted).
  const std::uint64_t clock_every = cfg.loop.clock_every();
  auto publish = [&](const run::StateSample& x) {
    const auto message = to_message(x);
    state_writer.publish(message);
    state_observers.add(message, x.status != run::PlantStatus::kRunning);
    if (x.step % clock_every == 0 || x.status != run::PlantStatus::kRunning) {
      clock_writer.publish(clock_message(x.t));
    }
  };

  publish(plant.current());
  for (;;) {
    const run::StateSample x = plant.current();
    if (plant.done()) {
      const run::ReferenceSample r = references.take(guard, x.step);
      acc.add(x, r);
      if (trace) trace->write(x, r, nullptr);
      break;
    }
    const auto u = from_message(guard.take(
        control_reader, [&x] { return "control for step " + std::to_string(x.step); },
        tn::controller));
    if (u.step != x.step) {
      throw LockstepError("plant_node: expected control for step " + std::to_string(x.step) +
                              ", received step " + std::to_string(u.step) + " from controller_node",
                          app::kExitPeerLost);
    }
    // x_k+1 first: the bookkeeping of step k below overlaps the controller's work.
    publish(plant.advance(u));
    const run::ReferenceSample r = references.take(guard, x.step);
    acc.add(x, r);
    acc.add(u);
    if (trace) trace->write(x, r, &u);
    if (options.progress && x.step > 0 && x.step % progress_every == 0) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      std::fprintf(stderr,
                   "[plant_node] t = %7.1f / %.0f s   e_V = %+9.4f ft/s   e_h = %+9.3f ft   "
                   "%.2fx real time, %.0f steps/s\n",
                   x.t, cfg.loop.horizon_s, acc.last_e_V(), acc.last_e_h(), x.t / wall,
                   static_cast<double>(x.step) / wall);
    }
  }
  guard.disarm();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  // Let every reader acknowledge the last sample before the writers go away.
  state_writer.wait_for_acknowledgments(std::chrono::seconds(2));
  state_observers.finish(std::chrono::seconds(2));
  clock_writer.wait_for_acknowledgments(std::chrono::seconds(2));

  return acc.finish(run::RunMode::kDistributed, plant.end_status(), plant.abort_reason(), wall);
}

}  // namespace fahv::plant_node
