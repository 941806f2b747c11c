#pragma once
// The ACKNACK submessages of one RTPS datagram (OMG DDSI-RTPS 2.3 §8.3.7.1,
// §9.4.5.3): which reader acknowledged which writer up to which sequence
// number. A node reads them off its own incoming datagrams (ack_transport.hpp)
// to know, per observer, what each one has received (ack_ledger.hpp).
//
// Layout read here: the 20-byte RTPS header ("RTPS", version, vendor, the
// sender's 12-byte GUID prefix), then submessages of a 4-byte header (id,
// flags, octetsToNextHeader; flag bit 0 = little endian). INFO_SRC (0x0c)
// replaces the sender's prefix; ACKNACK (0x06) is readerId, writerId, then the
// readerSNState set (bitmapBase high int32 + low uint32, numBits, bitmap
// words) and a count. Everything else is skipped; a datagram protected by
// DDS-Security (SRTPS_PREFIX) shows no ACKNACK. Malformed input ends the scan.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

namespace fahv::transport {

struct AckNack {
  std::array<std::uint8_t, 12> reader_prefix{};  // GUID prefix of the reader's participant
  std::array<std::uint8_t, 4> reader_entity{};   // readerId
  std::array<std::uint8_t, 4> writer_entity{};   // writerId
  /// Every sequence number below it is acknowledged (bitmapBase).
  std::int64_t base = 0;
  /// Sequence numbers at and above base the reader asks for again (set bits).
  std::uint32_t num_bits = 0;
};

/// Calls `on_acknack` for each ACKNACK in `datagram`; returns how many.
std::size_t for_each_acknack(std::span<const std::uint8_t> datagram,
                             const std::function<void(const AckNack&)>& on_acknack);

}  // namespace fahv::transport
