// The observable lane's writers against real Fast DDS readers (DDS domain
// 198): a keep-all reader that never takes its samples (its history holds 100)
// does not hold write(), and the writer's node counts, from the ACKNACKs the
// readers send (ack_transport.hpp), what that reader missed and that a
// reader that keeps up missed nothing.
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <memory>
#include <thread>

#include "fahv/transport/transport.hpp"

using namespace fahv::transport;
using namespace std::chrono_literals;
using fahv_msgs::msg::PlantState;

namespace {

ReaderGuid guid_of(const eprosima::fastrtps::rtps::GUID_t& g) {
  ReaderGuid r{};
  std::copy_n(g.guidPrefix.value, 12, r.begin());
  std::copy_n(g.entityId.value, 4, r.begin() + 12);
  return r;
}

TEST(ObserverLosses, AStalledReaderLosesItsOldestSamplesAndIsCounted) {
  // Readers and writer in one process: over UDP as between processes (Fast
  // DDS would deliver in memory and send no ACKNACK datagram).
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  const int domain = 198;
  // Each reader in a participant of its own, as observers in processes of their own.
  Participant pub(domain, "losses_pub"), sub(domain, "losses_sub"), stall(domain, "losses_stall");
  auto writer_owner =
      std::make_unique<Writer<PlantState>>(pub, "rt/fahv/plant/state", QosProfile::lookahead);
  Writer<PlantState>& writer = *writer_owner;
  writer.track_reader_losses();
  Reader<PlantState> fast(sub);

  // A keep-all reader with room for 100 samples that never takes one.
  auto& core = *stall.core();
  auto qos = reader_qos(QosProfile::lookahead);
  qos.resource_limits().max_samples = 100;
  qos.resource_limits().max_samples_per_instance = 100;
  qos.resource_limits().allocated_samples = 100;
  auto& topic =
      core.topic("rt/fahv/plant/state", "fahv_msgs::msg::dds_::PlantState_", QosProfile::lookahead);
  auto* stalled = core.subscriber().create_datareader(&topic, qos);
  ASSERT_NE(stalled, nullptr);

  for (int i = 0; i < 200 && writer.matched_count() < 2; ++i) std::this_thread::sleep_for(50ms);
  ASSERT_EQ(writer.matched_count(), 2u);
  std::this_thread::sleep_for(300ms);  // their first acknowledgments

  constexpr std::int64_t n = 20000;  // > 8192 (the writer's history) + 100
  auto slowest = 0ns;
  PlantState s;
  for (std::int64_t k = 0; k < n; ++k) {
    s.step(static_cast<std::uint64_t>(k));
    const auto t0 = std::chrono::steady_clock::now();
    writer.publish(s);  // KEEP_ALL would block here 5 s, then throw
    slowest = std::max(slowest, std::chrono::steady_clock::now() - t0);
    if (k % 64 == 63) std::this_thread::sleep_for(5ms);  // a loop's pace (12800 samples/s)
  }
  std::printf("[ measured ] slowest write %.3f ms\n",
              std::chrono::duration<double, std::milli>(slowest).count());
  EXPECT_FALSE(writer.wait_for_acknowledgments(500ms)) << "the stalled reader acknowledged all";

  PlantState got;
  std::int64_t received = 0;
  std::uint64_t last = 0;
  while (fast.wait_take(got, std::chrono::steady_clock::now() + 1s)) {
    EXPECT_TRUE(received == 0 || got.step() > last) << "out of order";
    last = got.step();
    ++received;
  }
  std::printf("[ measured ] the reader that keeps up received %lld of %lld\n",
              static_cast<long long>(received), static_cast<long long>(n));

  const auto losses = writer.reader_losses(true);
  ASSERT_EQ(losses.size(), 2u) << "one entry per matched reader";
  const ReaderGuid stalled_guid = guid_of(stalled->guid());
  for (const ReaderLoss& l : losses) {
    std::printf("[ measured ] %s: owed %lld, missed %lld\n",
                describe_reader(*pub.core(), l.reader).c_str(), static_cast<long long>(l.owed),
                static_cast<long long>(l.missed));
    EXPECT_EQ(l.owed, n);
    if (l.reader == stalled_guid) {
      // What it received (what its history of 100 took) is all it did not miss.
      std::int64_t kept = 0;
      PlantState sample;
      eprosima::fastdds::dds::SampleInfo info;
      while (stalled->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) ++kept;
      std::printf("[ measured ] the stalled reader held %lld samples\n",
                  static_cast<long long>(kept));
      EXPECT_GE(kept, 100);
      // Fast DDS's reader acknowledges a few samples its full history rejected
      // (measured: 0 to 3 of 19900), which count as received.
      EXPECT_LE(l.missed, n - kept);
      EXPECT_GE(l.missed, n - kept - 8);
    } else {
      // Normally 0; on a loaded machine it may fall behind too: what it is
      // counted to have missed is what it did not receive.
      EXPECT_LE(l.missed, n - received);
      EXPECT_GE(l.missed, n - received - 8);
    }
  }
  // The stalled reader takes its samples until it has caught up, and the
  // writer goes before it.
  // Fast DDS 2.9 can still deadlock deleting a writer that repairs a
  // reader's losses (StatefulWriter against its flow controller); the nodes'
  // watchdog then exits without waiting for Fast DDS (node_cli.hpp), and so
  // does this test, with its verdict, if the teardown below takes over 5 s.
  std::thread([failed = ::testing::Test::HasFailure()] {
    std::this_thread::sleep_for(5s);
    std::fprintf(stderr, "Fast DDS teardown hung: exiting with the test's verdict\n");
    std::fflush(stdout);
    std::_Exit(failed ? 1 : 0);
  }).detach();
  PlantState rest;
  eprosima::fastdds::dds::SampleInfo rest_info;
  for (int i = 0; i < 50 && !writer.wait_for_acknowledgments(100ms); ++i) {
    while (stalled->take_next_sample(&rest, &rest_info) == ReturnCode_t::RETCODE_OK) {
    }
  }
  writer_owner.reset();
  core.subscriber().delete_datareader(stalled);
}

}  // namespace
