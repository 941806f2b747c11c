#include "plant_loop.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "fahv/flight/plant_process.hpp"
#include "fahv/flight/trace.hpp"
#include "fahv/node/message_conversion.hpp"
#include "fahv/node/node_cli.hpp"
#include "fahv/node/observation_writer.hpp"
#include "fahv/node/peer_guard.hpp"
#include "fahv/node/reference_window.hpp"
#include "fahv/node/rescue_feed.hpp"
#include "fahv/transport/endpoint.hpp"
#include "fahv/transport/ros_graph.hpp"

namespace fahv::plant_node {

using namespace node;

namespace tn = transport::node;

flight::RunSummary run_plant_node(const PlantNodeOptions& options) {
  const NodeCommon& c = options.common;
  const auto& cfg = c.config;
  app::Watchdog watchdog = make_node_watchdog(std::string(tn::plant), c);  // outlives DDS
  flight::PlantProcess plant(cfg, c.nominal, c.gains);
  std::optional<flight::TraceWriter> trace;
  if (options.trace_file) trace.emplace(*options.trace_file);

  transport::Participant participant(c.domain_id, std::string(tn::plant), c.participant);
  // x_k to the controller on the lockstep lane; observers (ROS 2 tools) and the
  // recorder get it in batches.
  transport::Writer<fahv_msgs::msg::PlantState> state_writer(participant,
                                                             transport::Lane::lockstep);
  ObserverFeeds<fahv_msgs::msg::PlantStateBatch> state_observers(participant,
                                                                 cfg.loop.control_period_s);
  // The controls applied, for the recording should the controller die with
  // some of them unsent to the recorder.
  RescueFeed<fahv_msgs::msg::ControlBatch> control_rescue(participant);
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
                      {&control_rescue.endpoint(), c.extra_subscribers},
                      {&clock_writer, with_extras({std::string(tn::reference)})},
                      {&control_reader, {std::string(tn::controller)}},
                      {&references.endpoint(), {std::string(tn::reference)}}},
                     cfg.loop.startup_timeout_s, watchdog);

  flight::SummaryAccumulator acc(cfg.controller.name, reference::case_name(cfg.reference.which),
                                 cfg.loop.control_period_s);
  acc.enable_metrics(flight::make_flight_metrics(cfg, c.nominal, c.gains));
  const auto wall0 = std::chrono::steady_clock::now();
  const auto progress_every = static_cast<std::uint64_t>(
      std::max(1.0, std::round(cfg.loop.progress_interval_s / cfg.loop.control_period_s)));

  // /clock every clock_every() steps and at the last step (finished or aborted).
  const std::uint64_t clock_every = cfg.loop.clock_every();
  auto publish = [&](const flight::StateSample& x) {
    const auto message = to_message(x);
    state_writer.publish(message);
    state_observers.add(message, x.status != flight::PlantStatus::kRunning);
    if (x.step % clock_every == 0 || x.status != flight::PlantStatus::kRunning) {
      clock_writer.publish(clock_message(x.t));
    }
  };

  // A flight that stops early (a lost, silent or frozen peer, an intruder, a
  // signal) still gets its summary, status "failed" with the reason, written
  // before the DDS teardown.
  std::uint64_t states = 0;    // states computed and published
  std::uint64_t controls = 0;  // controls applied
  try {
    publish(plant.current());
    ++states;
    for (;;) {
      const flight::StateSample x = plant.current();
      watchdog.beat(x.step, "published the state of step");
      if (plant.done()) {
        const flight::ReferenceSample r = references.take(guard, x.step);
        acc.add(x, r);
        if (trace) trace->write(x, r, nullptr);
        break;
      }
      const auto u_message = guard.take(
          control_reader, [&x] { return "control for step " + std::to_string(x.step); },
          tn::controller);
      const auto u = from_message(u_message);
      if (u.step != x.step) {
        throw LockstepError("plant_node: expected control for step " + std::to_string(x.step) +
                                ", received step " + std::to_string(u.step) +
                                " from controller_node",
                            app::kExitPeerLost);
      }
      // x_k+1 first: the bookkeeping of step k below overlaps the controller's work.
      control_rescue.keep(u_message);
      ++controls;
      publish(plant.advance(u));
      ++states;
      const flight::ReferenceSample r = references.take(guard, x.step);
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
  } catch (const LockstepError& e) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const flight::RunSummary failed =
        acc.finish(flight::RunMode::kDistributed, flight::RunStatus::kFailed, e.what(), wall);
    trace.reset();
    if (options.on_summary) options.on_summary(failed);
    if (e.exit_code() == app::kExitPeerLost) {
      // Nothing flown is lost: what this node holds goes to the recorder.
      std::fprintf(stderr,
                   "plant_node: lost peer; flushing to the recorder what this node holds: "
                   "states computed %s, controls applied %s\n",
                   steps_text(states).c_str(), steps_text(controls).c_str());
      state_observers.finish(kLostPeerFlushTimeout);
      control_rescue.send(kLostPeerFlushTimeout);
    }
    throw;
  }
  guard.disarm();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  // Results first: the summary is written before any DDS entity is deleted;
  // from here on the watchdog bounds the shutdown (acknowledgements and the
  // deletion of the DDS entities).
  flight::RunSummary summary =
      acc.finish(flight::RunMode::kDistributed, plant.end_status(), plant.abort_reason(), wall);
  if (trace) trace->close();  // the last rows' write can fail too (a full disk): it says why
  if (options.on_summary) options.on_summary(summary);
  watchdog.begin_teardown(static_cast<int>(flight::exit_code_of(summary.status)));
  // Let every reader acknowledge the last sample before the writers go away.
  const ShutdownBudget budget;
  state_writer.wait_for_acknowledgments(budget.left());
  state_observers.finish(budget.left());
  clock_writer.wait_for_acknowledgments(budget.left());
  return summary;
}

}  // namespace fahv::plant_node
