// The ACKNACK reader (rtps_acknack.hpp) on datagrams laid out as DDSI-RTPS 2.3
// §8.3.3 and §9.4.5.3 give them, and the per-reader loss count
// (reader_losses.hpp) on acknowledgment histories.
#include "fahv/transport/reader_losses.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include "fahv/transport/ack_ledger.hpp"
#include "fahv/transport/rtps_acknack.hpp"

namespace {

using fahv::transport::AckNack;
using fahv::transport::ReaderGuid;
using fahv::transport::ReaderLosses;

struct Datagram {
  std::vector<std::uint8_t> bytes;
  explicit Datagram(std::uint8_t prefix_byte) {
    bytes = {'R', 'T', 'P', 'S', 2, 3, 0x01, 0x0f};
    for (int i = 0; i < 12; ++i) bytes.push_back(static_cast<std::uint8_t>(prefix_byte + i));
  }
  void u32(std::uint32_t v, bool little) {
    for (int i = 0; i < 4; ++i)
      bytes.push_back(static_cast<std::uint8_t>(v >> (little ? 8 * i : 8 * (3 - i))));
  }
  void header(std::uint8_t id, bool little, std::uint16_t length) {
    bytes.push_back(id);
    bytes.push_back(little ? 0x01 : 0x00);
    bytes.push_back(static_cast<std::uint8_t>(little ? length : length >> 8));
    bytes.push_back(static_cast<std::uint8_t>(little ? length >> 8 : length));
  }
  // ACKNACK: readerId, writerId, readerSNState (base, numBits, bitmap), count.
  void acknack(std::uint32_t reader, std::uint32_t writer, std::int64_t base, std::uint32_t bits,
               bool little, bool last = false) {
    const std::uint32_t words = (bits + 31) / 32;
    header(0x06, little, last ? 0 : static_cast<std::uint16_t>(8 + 12 + 4 * words + 4));
    u32(reader, false);  // entity ids are octet arrays: big-endian as written
    u32(writer, false);
    u32(static_cast<std::uint32_t>(base >> 32), little);
    u32(static_cast<std::uint32_t>(base), little);
    u32(bits, little);
    for (std::uint32_t w = 0; w < words; ++w) u32(0xffffffffu, little);
    u32(7, little);  // count
  }
  void info_src(std::uint8_t prefix_byte) {
    header(0x0c, true, 20);
    u32(0, true);
    bytes.insert(bytes.end(), {2, 3, 0x01, 0x0f});
    for (int i = 0; i < 12; ++i) bytes.push_back(static_cast<std::uint8_t>(prefix_byte + i));
  }
  void heartbeat(bool little) {  // 28 bytes of something else
    header(0x07, little, 28);
    for (int i = 0; i < 28; ++i) bytes.push_back(0);
  }
};

std::vector<AckNack> parse(const std::vector<std::uint8_t>& d) {
  std::vector<AckNack> out;
  fahv::transport::for_each_acknack(d, [&](const AckNack& a) { out.push_back(a); });
  return out;
}

TEST(RtpsAckNack, ReadsEveryAckNackInBothByteOrders) {
  Datagram d(0x10);
  d.heartbeat(true);
  d.acknack(0x00001204, 0x00001103, 5, 0, true);
  d.acknack(0x00000a07, 0x00000b02, (std::int64_t{1} << 32) + 3, 40, false);
  const auto acks = parse(d.bytes);
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[0].reader_prefix[0], 0x10);
  EXPECT_EQ(acks[0].reader_prefix[11], 0x1b);
  EXPECT_EQ((std::array<std::uint8_t, 4>{0x00, 0x00, 0x12, 0x04}), acks[0].reader_entity);
  EXPECT_EQ((std::array<std::uint8_t, 4>{0x00, 0x00, 0x11, 0x03}), acks[0].writer_entity);
  EXPECT_EQ(acks[0].base, 5);
  EXPECT_EQ(acks[1].base, (std::int64_t{1} << 32) + 3);
  EXPECT_EQ(acks[1].num_bits, 40u);
}

TEST(RtpsAckNack, InfoSourceNamesTheReaderAndTheLastSubmessageRunsToTheEnd) {
  Datagram d(0x10);
  d.info_src(0x40);
  d.acknack(1, 2, 9, 0, true, /*last=*/true);
  const auto acks = parse(d.bytes);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].reader_prefix[0], 0x40);
  EXPECT_EQ(acks[0].base, 9);
}

TEST(RtpsAckNack, MalformedDatagramsEndTheScanWithoutReadingPastThem) {
  Datagram d(0x10);
  d.acknack(1, 2, 9, 0, true);
  std::vector<std::uint8_t> cut(d.bytes.begin(), d.bytes.end() - 1);  // one byte short
  EXPECT_TRUE(parse(cut).empty());
  EXPECT_TRUE(parse({}).empty());
  std::vector<std::uint8_t> not_rtps = d.bytes;
  not_rtps[0] = 'X';
  EXPECT_TRUE(parse(not_rtps).empty());
  // A submessage length that claims more than the datagram holds.
  Datagram big(0x10);
  big.header(0x06, true, 0xffff);
  EXPECT_TRUE(parse(big.bytes).empty());
  // Secured (SRTPS_PREFIX 0x33): nothing readable.
  Datagram sec(0x10);
  sec.header(0x33, true, 20);
  for (int i = 0; i < 20; ++i) sec.bytes.push_back(0x06);
  EXPECT_TRUE(parse(sec.bytes).empty());
}

ReaderGuid guid(std::uint8_t b) {
  ReaderGuid g{};
  g[0] = b;
  return g;
}

TEST(AckLedger, CountsTheAcknowledgmentsOfTrackedWritersOnly) {
  fahv::transport::AckLedger ledger;
  std::atomic<std::int64_t> written{0};
  ledger.track({0, 0, 0x11, 0x03}, &written, 100);
  AckNack a;
  a.writer_entity = {0, 0, 0x11, 0x03};
  a.reader_entity = {0, 0, 0x12, 0x04};
  a.base = 1;
  ledger.record(a);  // first ACKNACK: owed from here
  written = 500;
  a.base = 501;  // acknowledged 1..500 only when 1..400 had left the history
  ledger.record(a);
  a.base = 20;  // an older ACKNACK arriving late changes nothing
  ledger.record(a);
  a.writer_entity = {0, 0, 0x99, 0x03};  // not tracked: ignored
  ledger.record(a);
  const auto losses = ledger.losses({0, 0, 0x11, 0x03}, {}, false);
  ASSERT_EQ(losses.size(), 1u);
  EXPECT_EQ(losses[0].missed, 400);
  EXPECT_EQ(losses[0].owed, 500);
  EXPECT_FALSE(losses[0].matched);
  EXPECT_TRUE(ledger.losses({0, 0, 0x99, 0x03}, {}, false).empty());
}

TEST(ReaderLosses, AReaderThatKeepsUpMissesNothing) {
  ReaderLosses l;
  const std::int64_t depth = 100;
  for (std::int64_t w = 0; w <= 1000; w += 10)
    l.on_ack(guid(1), std::max<std::int64_t>(w - 5, 1), w, depth);
  l.on_ack(guid(1), 1001, 1000, depth);
  const auto losses = l.losses(1000, depth, {guid(1)}, true);
  ASSERT_EQ(losses.size(), 1u);
  EXPECT_EQ(losses[0].missed, 0);
  EXPECT_EQ(losses[0].owed, 1000);
}

TEST(ReaderLosses, AStalledReaderMissesWhatItAcknowledgesLateAndWhatItNeverAcknowledges) {
  ReaderLosses l;
  const std::int64_t depth = 100;
  // Receives 1..30 in time; then only the writer's heartbeats move it on: it
  // acknowledges past what left the history (written - depth).
  for (std::int64_t w = 0; w <= 1000; w += 10) {
    const std::int64_t base = w <= 30 ? w + 1 : std::max<std::int64_t>(31, w - depth + 1);
    l.on_ack(guid(1), base, w, depth);
    l.on_ack(guid(2), w + 1, w, depth);
  }
  const auto mid = l.losses(1000, depth, {guid(1), guid(2)}, false);
  EXPECT_EQ(mid[0].missed, 870);  // 31..900: acknowledged after they had left
  const auto end = l.losses(1000, depth, {guid(1), guid(2)}, true);
  ASSERT_EQ(end.size(), 2u);
  EXPECT_EQ(end[0].missed, 970);  // and 901..1000, never acknowledged
  EXPECT_EQ(end[1].missed, 0);
}

TEST(ReaderLosses, AStoppedReaderThatResumesMissesWhatLeftWhileItWasStopped) {
  ReaderLosses l;
  const std::int64_t depth = 100;
  for (std::int64_t w = 0; w <= 500; w += 10) l.on_ack(guid(1), w + 1, w, depth);
  // Stopped (no ACKNACK) from 500 to 1500; then it gets what is left (1401..)
  // and a GAP for the rest.
  l.on_ack(guid(1), 1501, 1500, depth);
  EXPECT_EQ(l.losses(1500, depth, {guid(1)}, true)[0].missed, 900);  // 501..1400
}

TEST(ReaderLosses, AReaderStoppedBeforeItsFirstAcknowledgmentIsCountedFromItsMatch) {
  ReaderLosses l;
  const std::int64_t depth = 100;
  l.on_match(guid(1), 200);  // matched at 200, then never a single ACKNACK
  EXPECT_EQ(l.losses(1000, depth, {guid(1)}, false)[0].missed, 700);  // 201..900 are gone
  EXPECT_EQ(l.losses(1000, depth, {guid(1)}, true)[0].missed, 800);   // and 901..1000 at the end
  EXPECT_EQ(l.losses(1000, depth, {guid(1)}, true)[0].owed, 800);
}

TEST(ReaderLosses, AStoppedReaderDroppedForItsLeaseKeepsWhatItMissedUntilThen) {
  ReaderLosses l;
  const std::int64_t depth = 100;
  l.on_match(guid(1), 0);
  for (std::int64_t w = 10; w <= 300; w += 10) l.on_ack(guid(1), w + 1, w, depth);
  // Stopped at 300; its lease expires at 1000 (unmatched), the flight ends at 2000.
  l.on_unmatch(guid(1), 1000, depth);
  l.on_ack(guid(1), 1500, 1500, depth);  // nothing counts after it is gone
  const auto losses = l.losses(2000, depth, {}, true);
  EXPECT_FALSE(losses[0].matched);
  EXPECT_EQ(losses[0].missed, 600);  // 301..900 had left the history by 1000
  EXPECT_EQ(losses[0].owed, 1000);
}

TEST(ReaderLosses, AReaderIsOwedOnlyWhatIsWrittenAfterItsFirstAcknowledgment) {
  ReaderLosses l;
  const std::int64_t depth = 100;
  l.on_ack(guid(1), 1, 400, depth);    // a late joiner: first ACKNACK at 400
  l.on_ack(guid(1), 401, 400, depth);  // the writer's GAP for 1..400: not owed
  for (std::int64_t w = 410; w <= 700; w += 10) l.on_ack(guid(1), w + 1, w, depth);
  const auto matched = l.losses(700, depth, {guid(1)}, true);
  EXPECT_EQ(matched[0].first, 401);
  EXPECT_EQ(matched[0].owed, 300);
  EXPECT_EQ(matched[0].missed, 0);
  // Gone (unmatched): nothing more is counted against it at the end.
  const auto gone = l.losses(900, depth, {}, true);
  EXPECT_FALSE(gone[0].matched);
  EXPECT_EQ(gone[0].missed, 0);
}

}  // namespace
