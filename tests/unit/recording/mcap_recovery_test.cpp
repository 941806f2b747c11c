// Recovery of files without a valid footer: truncated anywhere, or with a
// corrupt chunk, the reader returns the messages of every complete chunk before.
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

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::filesystem::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(s.data(), static_cast<std::streamsize>(s.size()));
}

std::vector<std::uint32_t> sequences(const McapReader& r) {
  std::vector<std::uint32_t> v;
  r.for_each_message([&](const MessageView& m) { v.push_back(m.sequence); });
  return v;
}

class Recovery : public ::testing::TestWithParam<Compression> {};

TEST_P(Recovery, TruncatedFileYieldsAPrefixOfCompleteChunks) {
  const auto dir = testing::unit_dir("recov");
  const auto file = dir / "full.mcap";
  McapWriterOptions opt;
  opt.compression = GetParam();
  opt.chunk_size = 2048;
  constexpr std::uint32_t kN = 600;
  {
    McapWriter w(file, opt);
    const auto s = w.add_schema("t/msg/T", "ros2msg", "uint8 a\n");
    const auto c = w.add_channel(s, "/t", "cdr");
    for (std::uint32_t i = 0; i < kN; ++i) w.write(c, i, i, i, payload(40, i));
  }
  const std::string full = read_all(file);
  // Magic (8 bytes), then the Header record: opcode, uint64 length, content.
  std::uint64_t header_length = 0;
  std::memcpy(&header_length, full.data() + 9, sizeof header_length);
  const std::size_t header_end = 8 + 9 + header_length;
  const auto cut_file = dir / "cut.mcap";
  std::size_t previous = 0;
  std::size_t recovered_max = 0;
  for (std::size_t cut = 8; cut <= full.size(); cut += 97) {
    write_bytes(cut_file, full.substr(0, cut));
    if (cut < header_end) {
      // Not even the Header is whole: nothing to recover, a clear error.
      try {
        const McapReader r(cut_file);
        ADD_FAILURE() << "a file cut at " << cut << " inside its Header was read";
      } catch (const McapError& e) {
        EXPECT_NE(std::string(e.what()).find("no complete record after the magic bytes"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find(cut_file.string()), std::string::npos);
      }
      continue;
    }
    const McapReader r(cut_file);
    EXPECT_EQ(r.summary().source, SummarySource::recovery) << cut;
    EXPECT_FALSE(r.summary().recovery_reason.empty());
    const auto seq = sequences(r);
    EXPECT_EQ(seq.size(), r.summary().statistics.message_count);
    for (std::size_t i = 0; i < seq.size(); ++i) ASSERT_EQ(seq[i], i) << "cut " << cut;
    EXPECT_GE(seq.size(), previous) << "cut " << cut;
    previous = seq.size();
    recovered_max = std::max(recovered_max, seq.size());
    EXPECT_LE(r.summary().readable_bytes, cut);
  }
  EXPECT_EQ(recovered_max, kN);  // a cut in the summary still recovers everything

  // Missing only the final magic byte: recovery, all messages.
  write_bytes(cut_file, full.substr(0, full.size() - 1));
  const McapReader almost(cut_file);
  EXPECT_EQ(almost.summary().source, SummarySource::recovery);
  EXPECT_EQ(sequences(almost).size(), kN);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, Recovery, fahv::testing::kAllCompressions,
                         fahv::testing::compression_param_name);

TEST(Recovery, CorruptChunkStopsTheScanBeforeIt) {
  const auto dir = testing::unit_dir("corrupt");
  const auto file = dir / "c.mcap";
  McapWriterOptions opt;
  opt.compression = Compression::none;
  opt.chunk_size = 1024;
  std::uint64_t chunks = 0;
  {
    McapWriter w(file, opt);
    const auto c = w.add_channel(0, "/t", "cdr");
    for (std::uint32_t i = 0; i < 200; ++i) w.write(c, i, i, i, payload(40, i));
    w.close();
    chunks = w.statistics().chunk_count;
  }
  ASSERT_GT(chunks, 4U);
  std::string bytes = read_all(file);
  bytes.resize(bytes.size() * 2 / 3);  // drop the footer
  bytes[bytes.size() / 2] =
      static_cast<char>(bytes[bytes.size() / 2] ^ 0x5A);  // corrupt a middle chunk
  write_bytes(file, bytes);
  const McapReader r(file);
  EXPECT_EQ(r.summary().source, SummarySource::recovery);
  const auto seq = sequences(r);
  EXPECT_GT(seq.size(), 0U);
  EXPECT_LT(seq.size(), 200U * 2 / 3);
  for (std::size_t i = 0; i < seq.size(); ++i) ASSERT_EQ(seq[i], i);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fahv::recording
