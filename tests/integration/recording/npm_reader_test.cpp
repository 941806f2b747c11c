// The C++ McapWriter checked by an independent reader: tools/npm/verify_mcap.mjs
// (@mcap/core + @foxglove/rosmsg + @foxglove/rosmsg2-serialization) must read
// every message of every topic back with exactly the values written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compression_params.hpp"
#include "fahv/recording/mcap_reader.hpp"
#include "mini_json.hpp"
#include "npm_check.hpp"
#include "synthetic_run.hpp"
#include "test_support.hpp"

namespace fahv::recording::testing {

void expect_node_matches(const Json& root, const std::vector<SyntheticTopic>& topics,
                         std::size_t max_messages) {
  const Json& jt = root["topics"];
  for (const auto& t : topics) {
    SCOPED_TRACE(t.topic);
    const std::size_t n = std::min(max_messages, t.messages.size());
    ASSERT_TRUE(jt.has(t.topic));
    const Json& topic = jt[t.topic];
    EXPECT_EQ(topic["schema"].text, t.type);
    EXPECT_EQ(topic["messageEncoding"].text, "cdr");
    ASSERT_EQ(topic["count"].text, std::to_string(n));
    const Json& msgs = topic["messages"];
    ASSERT_EQ(msgs.items.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& want = t.messages[i];
      const Json& got = msgs.items[i];
      ASSERT_EQ(got["sequence"].text, std::to_string(want.sequence)) << "message " << i;
      ASSERT_EQ(got["logTime"].text, std::to_string(want.log_time)) << "message " << i;
      std::map<std::string, const Json*> flat;
      got["data"].flatten("", flat);
      ASSERT_EQ(flat.size(), want.values.numbers.size() + want.values.integers.size() +
                                 want.values.strings.size())
          << "message " << i;
      for (const auto& [path, v] : want.values.numbers) {
        ASSERT_TRUE(flat.count(path)) << path;
        ASSERT_EQ(std::stod(flat[path]->text), v)
            << t.topic << " message " << i << " field " << path << " text " << flat[path]->text;
      }
      for (const auto& [path, v] : want.values.integers) {
        ASSERT_TRUE(flat.count(path)) << path;
        ASSERT_EQ(flat[path]->text, v) << t.topic << " message " << i << " field " << path;
      }
    }
  }
}

namespace {

class NpmReader : public ::testing::TestWithParam<Compression> {};

TEST_P(NpmReader, DecodesEveryValueTheCppWriterWrote) {
  require_npm_reader();
  const auto dir = fresh_dir("npm");
  const auto file = dir / "run.mcap";
  McapWriterOptions opt;
  opt.compression = GetParam();
  opt.chunk_size = 16 * 1024;
  std::vector<SyntheticTopic> topics;
  {
    McapWriter w(file, opt);
    SyntheticRun run(w);
    for (std::uint64_t k = 0; k < 400; ++k) run.step(k);
    w.close();
    topics = run.topics;
    EXPECT_GT(w.statistics().chunk_count, 5U);
  }
  const CommandResult r = run_node_verifier(file, {"--all"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const Json root = JsonParser(r.out).parse();
  EXPECT_EQ(root["mode"].text, "indexed");
  EXPECT_EQ(root["profile"].text, "ros2");
  EXPECT_EQ(root["messageCount"].text, "1600");
  expect_node_matches(root, topics, SIZE_MAX);

  // The streaming reader (recovery mode) reads the complete file the same way.
  const CommandResult s = run_node_verifier(file, {"--recover", "--all"});
  ASSERT_EQ(s.exit_code, 0) << s.out;
  const Json sroot = JsonParser(s.out).parse();
  EXPECT_EQ(sroot["mode"].text, "stream");
  EXPECT_EQ(sroot["complete"].text, "true");
  expect_node_matches(sroot, topics, SIZE_MAX);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, NpmReader, fahv::testing::kAllCompressions,
                         fahv::testing::compression_param_name);

TEST(NpmReader, QosMetadataAndSchemaTextReachTheReader) {
  require_npm_reader();
  const auto dir = fresh_dir("npm_meta");
  const auto file = dir / "run.mcap";
  {
    McapWriter w(file);
    SyntheticRun run(w);
    run.step(0);
  }
  const McapReader reader(file);
  for (const auto& [id, ch] : reader.summary().channels) {
    EXPECT_EQ(ch.message_encoding, "cdr");
    EXPECT_TRUE(ch.metadata.count("offered_qos_profiles")) << ch.topic;
  }
  const CommandResult r = run_node_verifier(file, {});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const Json root = JsonParser(r.out).parse();
  EXPECT_EQ(root["statistics"]["messageCount"].text, "4");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fahv::recording::testing
