// McapWriter -> McapReader round trips with every compression, and writer errors.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "compression_params.hpp"
#include "fahv/recording/mcap_reader.hpp"
#include "fahv/recording/mcap_writer.hpp"
#include "test_files.hpp"

namespace fahv::recording {
namespace {

using testing::payload;
using testing::unit_dir;

struct Written {
  std::uint16_t channel;
  std::uint32_t seq;
  std::uint64_t t;
  std::vector<std::byte> data;
};

std::vector<Written> write_file(const std::filesystem::path& file, McapWriterOptions opt,
                                std::size_t n) {
  std::vector<Written> out;
  McapWriter w(file, opt);
  const auto s1 = w.add_schema("fahv_msgs/msg/PlantState", "ros2msg", "uint64 step\n");
  const auto s2 =
      w.add_schema("rosgraph_msgs/msg/Clock", "ros2msg", "builtin_interfaces/Time clock\n");
  const auto c1 =
      w.add_channel(s1, "/fahv/plant/state", "cdr", {{"offered_qos_profiles", "- history: 3\n"}});
  const auto c2 = w.add_channel(s2, "/clock", "cdr");
  EXPECT_EQ(s1, 1);
  EXPECT_EQ(c2, 2);
  for (std::size_t i = 0; i < n; ++i) {
    const auto ch = (i % 3 == 0) ? c2 : c1;
    Written m{ch, static_cast<std::uint32_t>(i), 1'000'000'000ULL + i * 10'000'000ULL,
              payload(133 + (i % 5), static_cast<unsigned>(i))};
    w.write(m.channel, m.seq, m.t, m.t + 1, m.data);
    out.push_back(std::move(m));
  }
  w.close();
  w.close();  // idempotent
  return out;
}

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, ReaderReturnsExactlyWhatWasWritten) {
  const auto dir = unit_dir("rt");
  const auto file = dir / "a.mcap";
  McapWriterOptions opt;
  opt.compression = GetParam();
  opt.chunk_size = 8 * 1024;
  const auto written = write_file(file, opt, 3000);

  const McapReader r(file);
  const auto& s = r.summary();
  EXPECT_EQ(s.source, SummarySource::summary) << s.recovery_reason;
  EXPECT_EQ(s.profile, "ros2");
  EXPECT_EQ(s.statistics.message_count, 3000U);
  EXPECT_EQ(s.statistics.channel_message_counts.at(1), 2000U);
  EXPECT_EQ(s.statistics.channel_message_counts.at(2), 1000U);
  EXPECT_EQ(s.statistics.message_start_time, 1'000'000'000ULL);
  EXPECT_EQ(s.statistics.message_end_time, 1'000'000'000ULL + 2999ULL * 10'000'000ULL);
  EXPECT_GT(s.statistics.chunk_count, 10U);
  ASSERT_EQ(s.chunk_compressions.size(), 1U);
  EXPECT_EQ(s.chunk_compressions.begin()->first, compression_name(GetParam()));
  EXPECT_EQ(s.chunk_compressions.begin()->second, s.statistics.chunk_count);
  EXPECT_EQ(s.schemas.at(2).data, "builtin_interfaces/Time clock\n");
  EXPECT_EQ(s.channels.at(1).topic, "/fahv/plant/state");
  EXPECT_EQ(s.channels.at(1).metadata.at("offered_qos_profiles"), "- history: 3\n");
  EXPECT_EQ(s.channels.at(2).message_encoding, "cdr");

  std::size_t i = 0;
  r.for_each_message([&](const MessageView& m) {
    ASSERT_LT(i, written.size());
    const auto& w = written[i++];
    EXPECT_EQ(m.channel_id, w.channel);
    EXPECT_EQ(m.sequence, w.seq);
    EXPECT_EQ(m.log_time, w.t);
    EXPECT_EQ(m.publish_time, w.t + 1);
    ASSERT_EQ(m.data.size(), w.data.size());
    EXPECT_EQ(std::memcmp(m.data.data(), w.data.data(), w.data.size()), 0);
  });
  EXPECT_EQ(i, written.size());

  // The same file read by the scan gives the same summary.
  const McapReader scan(file, ReadMode::force_recovery);
  EXPECT_EQ(scan.summary().source, SummarySource::recovery);
  EXPECT_EQ(scan.summary().statistics.message_count, 3000U);
  EXPECT_EQ(scan.summary().statistics.chunk_count, s.statistics.chunk_count);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, RoundTrip, fahv::testing::kAllCompressions,
                         fahv::testing::compression_param_name);

TEST(McapWriter, FileStartsAndEndsWithMagicAndEmptyFileIsValid) {
  const auto dir = unit_dir("magic");
  const auto file = dir / "empty.mcap";
  { McapWriter w(file); }
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GE(bytes.size(), 16U);
  EXPECT_EQ(std::memcmp(bytes.data(), kMcapMagic, 8), 0);
  EXPECT_EQ(std::memcmp(bytes.data() + bytes.size() - 8, kMcapMagic, 8), 0);
  const McapReader r(file);
  EXPECT_EQ(r.summary().source, SummarySource::summary);
  EXPECT_EQ(r.summary().statistics.message_count, 0U);
  std::filesystem::remove_all(dir);
}

TEST(McapWriter, ChunkDurationAndExplicitFlushStartNewChunks) {
  const auto dir = unit_dir("dur");
  McapWriterOptions opt;
  opt.max_chunk_duration_ns = 100'000'000;  // 0.1 s
  {
    McapWriter w(dir / "d.mcap", opt);
    const auto c = w.add_channel(0, "/x", "cdr");
    for (std::uint64_t i = 0; i < 100; ++i)
      w.write(c, 0, i * 10'000'000ULL, 0, payload(8, 1));  // 1 s
    w.flush_chunk();
    w.flush_chunk();  // nothing open: no empty chunk
    EXPECT_EQ(w.statistics().chunk_count, 10U);
  }
  EXPECT_EQ(McapReader(dir / "d.mcap").summary().statistics.chunk_count, 10U);
  std::filesystem::remove_all(dir);
}

TEST(McapWriter, ErrorsNameThePathAndNeverClobber) {
  const auto dir = unit_dir("err");
  const auto file = dir / "keep.mcap";
  { std::ofstream(file) << "precious"; }
  try {
    McapWriter w(file);
    FAIL() << "an existing file was replaced";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::filesystem::file_size(file), 8U);
  EXPECT_THROW(McapWriter(dir / "no" / "such" / "dir.mcap"), McapError);

  // Disk full: /dev/full fails every write with ENOSPC.
  McapWriterOptions opt;
  opt.overwrite = true;
  try {
    McapWriter w("/dev/full", opt);
    FAIL() << "writing to /dev/full succeeded";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }

  McapWriter w(dir / "ok.mcap");
  EXPECT_THROW(w.write(7, 0, 0, 0, payload(4, 0)), McapError);  // unknown channel
  EXPECT_THROW(w.add_channel(3, "/x", "cdr"), McapError);       // unknown schema
  w.close();
  EXPECT_THROW(w.add_schema("a", "b", "c"), McapError);  // closed
  std::filesystem::remove_all(dir);
}

TEST(McapReader, RejectsNonMcapFilesNamingThem) {
  const auto dir = unit_dir("bad");
  const auto file = dir / "text.mcap";
  { std::ofstream(file) << "this is not an mcap file at all"; }
  try {
    McapReader r(file);
    FAIL();
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos);
  }
  EXPECT_THROW(McapReader(dir / "missing.mcap"), McapError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fahv::recording
