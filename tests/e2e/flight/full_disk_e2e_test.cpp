// fly.sh --trace on a full disk (issue 26, finding 7): the run folder on a
// 256 KiB tmpfs that the trace fills within the first second of flight. The
// flight fails, its FAILED file gives the cause in the plant's words (the
// trace file and "No space left on device"), and what was written before
// (configuration, gains, the trace's rows) is intact. Needs CAP_SYS_ADMIN to
// mount the tmpfs (skipped otherwise). DDS domain 184 (the
// valid range ends at 232).
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>

#include "csv_rows.hpp"
#include "lockstep_run.hpp"

namespace fahv::e2e {
namespace {

using namespace std::chrono_literals;

TEST(FullDisk, TraceOnAFullDiskFailsTheFlightAndFailedNamesTheCause) {
  const auto dir = fresh_dir("full_disk");
  const auto run = dir / "run";
  std::filesystem::create_directories(run);
  if (::mount("tmpfs", run.c_str(), "tmpfs", 0, "size=256k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << ")";
  struct Unmount {
    std::filesystem::path p;
    ~Unmount() { ::umount(p.c_str()); }
  } unmount{run};

  std::string fly_log;
  {
    ProcessGroup g(dir);
    const auto fly = g.start("fly", fly_sh("case1", "5", 184, run, {"--no-record", "--trace"}));
    ASSERT_TRUE(g.wait_all(120s)) << g.log(fly);
    fly_log = g.log(fly);
    EXPECT_NE(g.exit_code(fly), 0) << fly_log;
  }
  const std::string failed = read_file(run / "FAILED");
  EXPECT_NE(failed.find("failed: plant_node"), std::string::npos) << failed << "\n" << fly_log;
  EXPECT_NE(failed.find("cause: plant_node: " + (run / "trace.csv").string() +
                        ": write failed (No space left on device)"),
            std::string::npos)
      << failed << "\n"
      << fly_log;
  // Written before the disk filled: untouched.
  EXPECT_EQ(read_file(run / "config" / "vehicle.yaml"), read_file(FAHV_CONFIG_DIR "/vehicle.yaml"));
  EXPECT_NE(read_file(run / "gains.yaml").find("\ncontent_sha256: \""), std::string::npos);
  const std::string trace = read_file(run / "trace.csv");
  ASSERT_NE(trace.find('\n'), std::string::npos);
  EXPECT_GT(fahv::testing::whole_csv_rows(trace), 10);
}

}  // namespace
}  // namespace fahv::e2e
