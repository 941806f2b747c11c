// The CDR decoder against bytes serialized by hand following XCDR1 rules
// (little-endian, encapsulation 00 01 00 00, alignment after the header).
#include "fahv/recording/cdr_decoder.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

namespace fahv::recording {
namespace {

const char* kSchema =
    "# test root\n"
    "int8 a            # [m] alpha\n"
    "uint16 b\n"
    "float64 c         # [s]\n"
    "string name\n"
    "float32[2] f      # u [V], w [A]\n"
    "uint32[] seq\n"
    "int16[<=3] bseq\n"
    "Sub sub\n"
    "uint8[4] tag      # [-] ASCII tag\n"
    "Sub[2] subs\n"
    "bool flag\n"
    "================================================================================\n"
    "MSG: p/msg/Sub\n"
    "uint8 k\n"
    "float64 v\n";

std::vector<std::byte> hex(const std::string& h) {
  std::vector<std::byte> out;
  std::istringstream in(h);
  std::string b;
  while (in >> b) out.push_back(static_cast<std::byte>(std::stoul(b, nullptr, 16)));
  return out;
}

const std::string kBytes =
    "00 01 00 00 "                                      // encapsulation: CDR little-endian
    "FD 00 34 12 00 00 00 00 "                          // a=-3, pad, b=0x1234, pad to 8
    "00 00 00 00 00 00 F8 3F "                          // c=1.5 at 8
    "04 00 00 00 61 62 63 00 "                          // name "abc" (length 4 incl. NUL) at 16
    "00 00 20 40 00 00 80 BF "                          // f = {2.5f, -1.0f} at 24
    "02 00 00 00 07 00 00 00 00 28 6B EE "              // seq = {7, 4000000000} at 32
    "03 00 00 00 FF FF 02 00 2C 01 "                    // bseq = {-1, 2, 300} at 44
    "09 00 "                                            // sub.k = 9 at 54, pad
    "9A 99 99 99 99 99 B9 3F "                          // sub.v = 0.1 at 56
    "6F 6B 00 00 "                                      // tag "ok" at 64
    "01 00 00 00 00 00 00 00 00 00 00 40 "              // subs[0] = {1, 2.0} at 68/72
    "02 00 00 00 00 00 00 00 00 00 00 00 00 00 E0 BF "  // subs[1] = {2, -0.5} at 80/88
    "01";                                               // flag = true at 96

TEST(CdrFlattener, ColumnsFollowTheCommentConvention) {
  const CdrFlattener f(parse_ros2msg_schema("p/msg/Root", kSchema));
  std::vector<std::string> headers;
  for (const auto& c : f.columns()) headers.push_back(c.header());
  const std::vector<std::string> want = {
      "a [m]", "b",     "c [s]",   "name",     "f.u [V]",  "f.w [A]",  "seq",      "bseq",
      "sub.k", "sub.v", "tag [-]", "subs.0.k", "subs.0.v", "subs.1.k", "subs.1.v", "flag"};
  EXPECT_EQ(headers, want);
}

TEST(CdrFlattener, DecodesHandSerializedBytes) {
  const CdrFlattener f(parse_ros2msg_schema("p/msg/Root", kSchema));
  std::vector<FieldValue> v;
  f.decode(hex(kBytes), v);
  ASSERT_EQ(v.size(), 16U);
  EXPECT_EQ(std::get<std::int64_t>(v[0]), -3);
  EXPECT_EQ(std::get<std::uint64_t>(v[1]), 0x1234U);
  EXPECT_EQ(std::get<double>(v[2]), 1.5);
  EXPECT_EQ(std::get<std::string>(v[3]), "abc");
  EXPECT_EQ(std::get<float>(v[4]), 2.5F);
  EXPECT_EQ(std::get<float>(v[5]), -1.0F);
  EXPECT_EQ(std::get<std::string>(v[6]), "7 4000000000");
  EXPECT_EQ(std::get<std::string>(v[7]), "-1 2 300");
  EXPECT_EQ(std::get<std::uint64_t>(v[8]), 9U);
  EXPECT_EQ(std::get<double>(v[9]), 0.1);
  EXPECT_EQ(std::get<std::string>(v[10]), "ok");
  EXPECT_EQ(std::get<std::uint64_t>(v[11]), 1U);
  EXPECT_EQ(std::get<double>(v[12]), 2.0);
  EXPECT_EQ(std::get<std::uint64_t>(v[13]), 2U);
  EXPECT_EQ(std::get<double>(v[14]), -0.5);
  EXPECT_EQ(std::get<std::uint64_t>(v[15]), 1U);
}

TEST(CdrFlattener, RejectsTruncatedBadHeaderAndOverlongBoundedSequences) {
  const CdrFlattener f(parse_ros2msg_schema("p/msg/Root", kSchema));
  std::vector<FieldValue> v;
  auto bytes = hex(kBytes);
  auto cut = bytes;
  cut.resize(60);
  try {
    f.decode(cut, v);
    FAIL();
  } catch (const CdrError& e) {
    EXPECT_NE(std::string(e.what()).find("sub.v"), std::string::npos) << e.what();
  }
  auto be = bytes;
  be[1] = std::byte{0};  // big-endian encapsulation
  EXPECT_THROW(f.decode(be, v), CdrError);
  auto over = bytes;
  over[4 + 44] = std::byte{4};  // bseq has 4 elements > bound 3
  EXPECT_THROW(f.decode(over, v), CdrError);
}

TEST(FormatValue, FullPrecisionShortestText) {
  EXPECT_EQ(format_value(0.1), "0.1");
  EXPECT_EQ(format_value(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_value(1e300), "1e+300");
  EXPECT_EQ(format_value(2.5F), "2.5");
  EXPECT_EQ(format_value(std::numeric_limits<std::uint64_t>::max()), "18446744073709551615");
  EXPECT_EQ(format_value(std::int64_t{-42}), "-42");
  for (double x : {7702.08 + 0.123456789, -1e-300, 85000.1})
    EXPECT_EQ(std::stod(format_value(x)), x);
}

}  // namespace
}  // namespace fahv::recording
