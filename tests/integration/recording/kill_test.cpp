// A writer killed with SIGKILL leaves a file that both the npm streaming reader
// and the C++ reader's recovery scan read up to the last complete chunk.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "child_process.hpp"
#include "fahv/recording/cdr_decoder.hpp"
#include "fahv/recording/mcap_reader.hpp"
#include "mini_json.hpp"
#include "npm_check.hpp"
#include "test_support.hpp"

namespace fahv::recording::testing {
namespace {

TEST(KillDashNine, RecoveryReadsEveryCompleteChunk) {
  require_npm_reader();
  const auto dir = fresh_dir("kill");
  const auto file = dir / "killed.mcap";
  // stdout (the writer's progress) goes to a log next to the file.
  fahv::testing::ChildProcess child("mcap_forever_writer", {FAHV_FOREVER_WRITER, file.string()},
                                    dir / "writer.log");

  // Wait until several chunks are on disk.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto size = std::filesystem::file_size(file, ec);
    if (!ec && size > 200 * 1024) break;
    ASSERT_TRUE(child.running()) << "the writer exited early with code "
                                 << child.exit_code().value_or(-1) << ": " << child.log_text();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(child.kill_and_reap(), 128 + SIGKILL);
  ASSERT_GT(std::filesystem::file_size(file), 200U * 1024U)
      << "the writer did not produce chunks in 30 s";

  // C++: no footer, so the summary comes from the recovery scan.
  const McapReader reader(file);
  const McapSummary& s = reader.summary();
  EXPECT_EQ(s.source, SummarySource::recovery) << s.recovery_reason;
  EXPECT_EQ(s.profile, "ros2");
  EXPECT_GE(s.statistics.chunk_count, 10U);
  EXPECT_EQ(s.channels.size(), 4U);
  ASSERT_GT(s.statistics.message_count, 0U);
  EXPECT_LE(s.readable_bytes, s.file_size);

  // Every recovered plant message decodes and is consistent (t = 0.01 step).
  std::uint16_t plant = 0;
  for (const auto& [id, ch] : s.channels)
    if (ch.topic == "/fahv/plant/state") plant = id;
  const auto& schema = s.schemas.at(s.channels.at(plant).schema_id);
  const CdrFlattener flat(parse_ros2msg_schema(schema.name, schema.data));
  std::vector<FieldValue> values;
  std::uint64_t count = 0;
  std::uint64_t plant_count = 0;
  reader.for_each_message([&](const MessageView& m) {
    ++count;
    if (m.channel_id != plant) return;
    flat.decode(m.data, values);
    const auto step = std::get<std::uint64_t>(values.at(2));
    EXPECT_EQ(step, m.sequence);
    EXPECT_EQ(std::get<double>(values.at(3)), 0.01 * static_cast<double>(step));
    ++plant_count;
  });
  EXPECT_EQ(count, s.statistics.message_count);
  EXPECT_EQ(plant_count, s.statistics.channel_message_counts.at(plant));

  // npm: the streaming reader finds exactly the same messages.
  const CommandResult r = run_node_verifier(file, {"--recover", "--first", "1", "--last", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const Json root = JsonParser(r.out).parse();
  EXPECT_EQ(root["complete"].text, "false");
  EXPECT_EQ(root["messageCount"].text, std::to_string(count));
  EXPECT_EQ(root["chunkCount"].text, std::to_string(s.statistics.chunk_count));
  EXPECT_EQ(root["topics"]["/fahv/plant/state"]["count"].text, std::to_string(plant_count));
  const Json& last = root["topics"]["/fahv/plant/state"]["last"].items.at(0);
  EXPECT_EQ(last["data"]["step"].text, std::to_string(plant_count - 1));

  // The indexed reader refuses the file (no footer) rather than misreading it.
  EXPECT_NE(run_node_verifier(file, {}).exit_code, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fahv::recording::testing
