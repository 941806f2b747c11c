// The per-step trace on a full disk: the writer's error names the file and
// the system's reason, the rows written before the failure stay readable, and
// other files on the same filesystem are untouched.
#include "fahv/flight/trace.hpp"

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "csv_rows.hpp"

namespace fahv::flight {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

// Writes rows until the writer throws (at most `max_rows`, then closes);
// returns the message ("" if nothing failed).
std::string write_until_failure(TraceWriter& w, int max_rows) {
  StateSample x;
  ReferenceSample r;
  ControlSample u;
  try {
    for (int k = 0; k < max_rows; ++k) {
      x.step = static_cast<std::uint64_t>(k);
      x.t = 0.001 * k;
      x.x.setConstant(1.0 / 3.0 + k);
      w.write(x, r, &u);
    }
    w.close();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(TraceWriter, AFullDeviceNamesTheFileAndTheReason) {
  TraceWriter w("/dev/full");
  const std::string msg = write_until_failure(w, 1000);
  EXPECT_NE(msg.find("/dev/full: write failed (No space left on device)"), std::string::npos)
      << msg;
}

// The last rows sit in the stdio buffer until close(): their failure is
// reported there, not lost in a destructor.
TEST(TraceWriter, CloseReportsTheLastRowsFailure) {
  TraceWriter w("/dev/full");
  StateSample x;
  ReferenceSample r;
  w.write(x, r, nullptr);  // one row: fits the buffer, no error yet
  try {
    w.close();
    FAIL() << "close() on /dev/full did not fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full: write failed (No space left on device)"),
              std::string::npos)
        << e.what();
  }
}

// A real filesystem that fills up: a 64 KiB tmpfs (needs CAP_SYS_ADMIN to
// mount; skipped otherwise). Another file written first must stay intact, and
// every complete line of the trace is a whole row.
class FullTmpfs : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("fahv_full_tmpfs_" + std::to_string(rd() % 1000000));
    fs::create_directories(dir_);
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=64k") != 0) {
      fs::remove(dir_);
      GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << ")";
    }
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount(dir_.c_str());
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
  bool mounted_ = false;
};

TEST_F(FullTmpfs, TheTraceFailsWithNoSpaceAndNothingElseIsDamaged) {
  const fs::path other = dir_ / "summary.json";
  const std::string other_text = "{\"status\": \"finished\"}\n";
  std::ofstream(other) << other_text;
  const fs::path file = dir_ / "trace.csv";
  std::string msg;
  {
    TraceWriter w(file);
    msg = write_until_failure(w, 100000);  // ~900 bytes a row: 64 KiB fill in < 100
  }
  EXPECT_NE(msg.find(file.string() + ": write failed (No space left on device)"), std::string::npos)
      << msg;
  EXPECT_EQ(read_text(other), other_text);
  const std::string trace = read_text(file);
  ASSERT_FALSE(trace.empty());
  EXPECT_GT(fahv::testing::whole_csv_rows(trace), 10);
}

}  // namespace
}  // namespace fahv::flight
