// fahv_stray_participant: a participant that should not be in a flight, for
// the fault tests and benchmarks/faults/fault_table.sh. One role per run:
//   --role control-writer   publishes bogus commands (Phi = 5, delta_e = -0.5 rad)
//                           on /fahv/control, lockstep lane, 100 per second
//   --role lockstep-reader  reads /fahv/plant/state on the lockstep lane, then
//                           leaves (deletes its participant) after --duration
//   --role slow-observer    reads /fahv/plant/state on the observable lane,
//                           --delay-ms per sample (a slow ROS 2 subscriber)
//   --role batch-writer     forges batch samples for the recorder: one
//                           PlantStateBatch (or --feed control: ControlBatch)
//                           of one sample every 10 ms on its batch feed, steps
//                           --step, --step + 1, ...; with --partition P
//                           (repeatable) its publisher is in those partitions
//                           (e.g. "fahv.*") instead of the flight's
//   --lane observable       control-writer / lockstep-reader on the observable
//                           lane instead (/fahv/control, /fahv/plant/state)
//   --blind                 control-writer: publish even when no reader matched
// It joins the flight given by --flight-id (default: "default") on --domain,
// with --security DIR as the node of its --name would (its own certificate
// and permissions, or a stranger's), prints
//   received R published P matched M
// (M: the most remote endpoints matched at once; P: samples) and exits after
// --duration seconds (or on SIGTERM); a batch-writer first waits up to 1 s for
// its readers' acknowledgments. An endpoint that cannot be created (a permission
// denied under DDS-Security) is printed as "refused: ..." with 0 counts, exit 3.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "fahv/app/signals.hpp"
#include "fahv/node/message_conversion.hpp"
#include "fahv/node/network_cli.hpp"
#include "fahv/transport/endpoint.hpp"
#include "fahv/transport/qos.hpp"
#include "fahv/transport/raw_reader.hpp"

namespace ft = fahv::transport;
namespace fdds = eprosima::fastdds::dds;

namespace {

// The forged batches of --role batch-writer: one sample each, steps from
// `first_step` up, in `partitions` (empty: the flight's observable publisher).
template <class Batch>
void forge_batches(ft::Participant& participant, const std::vector<std::string>& partitions,
                   std::uint64_t first_step, const std::function<bool()>& running, long& published,
                   std::size_t& matched) {
  using Traits = ft::MessageTraits<Batch>;
  auto& core = *participant.core();
  fdds::Publisher* publisher = &core.publisher();
  if (!partitions.empty()) {
    fdds::PublisherQos q = fdds::PUBLISHER_QOS_DEFAULT;
    for (const auto& p : partitions) q.partition().push_back(p.c_str());
    publisher = core.participant().create_publisher(q, nullptr);
    if (publisher == nullptr) throw std::runtime_error("could not create the publisher");
  }
  const std::string type = typename Traits::PubSubType().getName();
  fdds::Topic& topic = core.topic(Traits::topic.dds_name, type, Traits::topic.qos);
  fdds::DataWriter* writer =
      publisher->create_datawriter(&topic, ft::writer_qos(Traits::topic.qos, type), nullptr);
  if (writer == nullptr) {
    throw std::runtime_error(std::string("could not create a writer on ") +
                             std::string(Traits::topic.dds_name) + " (partitions " +
                             (partitions.empty() ? std::string("of the flight") : partitions[0]) +
                             ")");
  }
  Batch batch;
  batch.count(1);
  std::uint64_t step = first_step;
  while (running()) {
    fdds::PublicationMatchedStatus st;
    writer->get_publication_matched_status(st);
    matched = std::max(matched, static_cast<std::size_t>(st.current_count));
    if (st.current_count > 0) {
      auto& sample = batch.samples()[0];
      sample.step(step++);
      sample.t(0.001 * static_cast<double>(step));
      if (writer->write(&batch)) ++published;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  publisher->delete_datawriter(writer);
  if (publisher != &core.publisher()) core.participant().delete_publisher(publisher);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"a participant that intrudes on a flight (tests)", "fahv_stray_participant"};
  int domain = 0;
  std::string role, name = "stray_node";
  double duration_s = 5.0, delay_ms = 2.0;
  std::string lane_name = "lockstep";
  bool blind = false;
  ft::ParticipantOptions options;
  app.add_option("--domain", domain)->required();
  app.add_option("--role", role)
      ->required()
      ->check(
          CLI::IsMember({"control-writer", "lockstep-reader", "slow-observer", "batch-writer"}));
  app.add_option("--name", name, "participant name");
  app.add_option("--duration", duration_s, "seconds before it leaves");
  app.add_option("--delay-ms", delay_ms, "slow-observer: milliseconds per sample");
  app.add_option("--lane", lane_name, "control-writer / lockstep-reader: the lane")
      ->check(CLI::IsMember({"lockstep", "observable"}));
  app.add_flag("--blind", blind, "control-writer: publish whether matched or not");
  std::string feed = "plant_state";
  std::uint64_t first_step = 1'000'000'000;
  std::vector<std::string> partitions;
  app.add_option("--feed", feed, "batch-writer: the batch feed")
      ->check(CLI::IsMember({"plant_state", "control"}));
  app.add_option("--step", first_step, "batch-writer: the first forged step");
  app.add_option("--partition", partitions, "batch-writer: its publisher's partitions");
  fahv::node::add_flight_network_options(app, options);
  CLI11_PARSE(app, argc, argv);
  fahv::app::install_stop_signals();

  const ft::Lane lane = lane_name == "lockstep" ? ft::Lane::lockstep : ft::Lane::observable;
  std::atomic<long> received{0};
  long published = 0;
  std::size_t matched = 0;
  auto report = [&] {
    std::printf("received %ld published %ld matched %zu\n", received.load(), published, matched);
    std::fflush(stdout);
  };
  try {
    ft::Participant participant(domain, name, options);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
    auto running = [&] {
      return !fahv::app::stop_requested() && std::chrono::steady_clock::now() < end;
    };
    std::fprintf(stderr, "fahv_stray_participant: %s as %s on domain %d, flight %s\n", role.c_str(),
                 name.c_str(), domain, options.flight_id.c_str());
    if (role == "control-writer") {
      ft::Writer<fahv_msgs::msg::Control> writer(participant, lane);
      fahv::flight::ControlSample u;
      u.u << 5.0, -0.5;
      while (running()) {
        matched = std::max(matched, writer.matched_count());
        if (blind || writer.matched_count() > 0) {
          writer.publish(fahv::node::to_message(u));
          ++published;
          ++u.step;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    } else if (role == "batch-writer") {
      if (feed == "control") {
        forge_batches<fahv_msgs::msg::ControlBatch>(participant, partitions, first_step, running,
                                                    published, matched);
      } else {
        forge_batches<fahv_msgs::msg::PlantStateBatch>(participant, partitions, first_step, running,
                                                       published, matched);
      }
    } else if (role == "lockstep-reader") {
      ft::Reader<fahv_msgs::msg::PlantState> reader(participant, lane);
      fahv_msgs::msg::PlantState x;
      while (running()) {
        matched = std::max(matched, reader.matched_count());
        if (reader.wait_take(x, std::chrono::milliseconds(20))) ++received;
      }
    } else {
      const auto delay = std::chrono::duration<double, std::milli>(delay_ms);
      ft::RawReader reader(participant,
                           ft::RawReaderOptions{std::string(ft::topic::plant_state.dds_name),
                                                std::string(ft::topic::plant_state.dds_type),
                                                ft::topic::plant_state.qos, true},
                           [&](ft::RawSample&&) {
                             ++received;
                             std::this_thread::sleep_for(delay);
                           });
      while (running()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      // Deleting a reader whose listener is asleep in a callback aborts inside
      // Fast DDS 2.9; a slow observer just leaves, as a killed one would.
      report();
      std::_Exit(0);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fahv_stray_participant: refused: %s\n", e.what());
    report();
    return 3;
  }
  report();
  return 0;
}
