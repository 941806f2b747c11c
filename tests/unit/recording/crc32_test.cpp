#include "fahv/recording/crc32.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace fahv::recording {
namespace {

// Bit-by-bit reference CRC-32 (IEEE, reflected).
std::uint32_t slow_crc(const std::string& s) {
  std::uint32_t c = 0xFFFFFFFFU;
  for (unsigned char b : s) {
    c ^= b;
    for (int i = 0; i < 8; ++i) c = (c & 1U) ? (c >> 1) ^ 0xEDB88320U : c >> 1;
  }
  return ~c;
}

TEST(Crc32, KnownVectors) {
  EXPECT_EQ(crc32(""), 0x00000000U);
  EXPECT_EQ(crc32("a"), 0xE8B7BE43U);
  EXPECT_EQ(crc32("123456789"), 0xCBF43926U);
  EXPECT_EQ(crc32("The quick brown fox jumps over the lazy dog"), 0x414FA339U);
}

TEST(Crc32, IncrementalEqualsOneShotAndMatchesBitwiseReference) {
  std::string s;
  for (int i = 0; i < 10007; ++i) s += static_cast<char>((i * 131 + 7) & 0xFF);
  const std::uint32_t whole = crc32(s);
  EXPECT_EQ(whole, slow_crc(s));
  for (std::size_t cut : {0UL, 1UL, 7UL, 8UL, 9UL, 4096UL, 10006UL}) {
    std::uint32_t c = crc32_update(0, s.data(), cut);
    c = crc32_update(c, s.data() + cut, s.size() - cut);
    EXPECT_EQ(c, whole) << cut;
  }
  for (std::size_t n = 0; n < 40; ++n)
    EXPECT_EQ(crc32(s.substr(3, n)), slow_crc(s.substr(3, n))) << n;
}

}  // namespace
}  // namespace fahv::recording
