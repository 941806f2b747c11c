#include "fahv/transport/rtps_acknack.hpp"

#include <algorithm>
#include <cstring>

namespace fahv::transport {

namespace {

constexpr std::uint8_t kAckNack = 0x06;
constexpr std::uint8_t kInfoSrc = 0x0c;
constexpr std::size_t kHeaderSize = 20;

std::uint32_t read_u32(const std::uint8_t* p, bool little) {
  return little ? (std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
                   std::uint32_t{p[3]} << 24)
                : (std::uint32_t{p[3]} | std::uint32_t{p[2]} << 8 | std::uint32_t{p[1]} << 16 |
                   std::uint32_t{p[0]} << 24);
}

}  // namespace

std::size_t for_each_acknack(std::span<const std::uint8_t> d,
                             const std::function<void(const AckNack&)>& on_acknack) {
  if (d.size() < kHeaderSize || std::memcmp(d.data(), "RTPS", 4) != 0) return 0;
  std::array<std::uint8_t, 12> source{};
  std::copy_n(d.data() + 8, 12, source.begin());
  std::size_t found = 0;
  std::size_t at = kHeaderSize;
  while (at + 4 <= d.size()) {
    const std::uint8_t id = d[at];
    const bool little = (d[at + 1] & 0x01) != 0;
    const std::uint16_t next = little ? static_cast<std::uint16_t>(d[at + 2] | d[at + 3] << 8)
                                      : static_cast<std::uint16_t>(d[at + 3] | d[at + 2] << 8);
    const std::size_t body = at + 4;
    // octetsToNextHeader 0: the submessage runs to the end of the datagram.
    const std::size_t end = next == 0 ? d.size() : body + next;
    if (end > d.size()) break;
    const std::size_t length = end - body;
    if (id == kInfoSrc && length >= 20) {
      std::copy_n(d.data() + body + 8, 12, source.begin());
    } else if (id == kAckNack && length >= 8 + 12) {
      AckNack a;
      a.reader_prefix = source;
      std::copy_n(d.data() + body, 4, a.reader_entity.begin());
      std::copy_n(d.data() + body + 4, 4, a.writer_entity.begin());
      const auto high = static_cast<std::int32_t>(read_u32(d.data() + body + 8, little));
      const std::uint32_t low = read_u32(d.data() + body + 12, little);
      a.base = static_cast<std::int64_t>(static_cast<std::uint64_t>(high) << 32 | low);
      a.num_bits = read_u32(d.data() + body + 16, little);
      on_acknack(a);
      ++found;
    }
    if (next == 0) break;
    at = end;
  }
  return found;
}

}  // namespace fahv::transport
