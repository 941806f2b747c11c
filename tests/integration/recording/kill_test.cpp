// A writer killed with SIGKILL leaves a file that both the npm streaming reader
// and the C++ reader's recovery scan read up to the last complete chunk.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "fahv/recording/cdr_decoder.hpp"
#include "fahv/recording/mcap_reader.hpp"
#include "mini_json.hpp"
#include "npm_check.hpp"
#include "test_support.hpp"

extern char** environ;

namespace fahv::recording::testing {
namespace {

// Kills (SIGKILL) and reaps the child however the test exits.
struct ChildGuard {
  pid_t pid = -1;
  ~ChildGuard() { stop(); }
  int stop() {
    int status = 0;
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      pid = -1;
    }
    return status;
  }
};

TEST(KillDashNine, RecoveryReadsEveryCompleteChunk) {
  require_npm_reader();
  const auto dir = fresh_dir("kill");
  const auto file = dir / "killed.mcap";
  ChildGuard child;
  const std::string exe = FAHV_FOREVER_WRITER;
  const std::string arg = file.string();
  char* argv[] = {const_cast<char*>(exe.c_str()), const_cast<char*>(arg.c_str()), nullptr};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  ASSERT_EQ(::posix_spawn(&child.pid, exe.c_str(), &fa, nullptr, argv, environ), 0) << exe;
  posix_spawn_file_actions_destroy(&fa);

  // Wait until several chunks are on disk.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto size = std::filesystem::file_size(file, ec);
    if (!ec && size > 200 * 1024) break;
    int early = 0;
    if (::waitpid(child.pid, &early, WNOHANG) == child.pid) {
      child.pid = -1;  // already reaped
      FAIL() << "the writer exited early with status " << early;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const int status = child.stop();
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
  ASSERT_GT(std::filesystem::file_size(file), 200U * 1024U) << "the writer did not produce chunks in 30 s";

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
