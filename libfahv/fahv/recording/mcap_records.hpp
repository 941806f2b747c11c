#pragma once
// MCAP record opcodes and the records fahvsim reads and writes (mcap.dev spec,
// major version 0). Integers little-endian; strings and maps uint32-prefixed.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace fahv::recording {

inline constexpr unsigned char kMcapMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class Opcode : std::uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  attachment = 0x09,
  attachment_index = 0x0A,
  statistics = 0x0B,
  metadata = 0x0C,
  metadata_index = 0x0D,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

// Record prefix: opcode (1 byte) + content length (8 bytes).
inline constexpr std::size_t kRecordPrefix = 9;

struct Schema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

// A Metadata record: a named string map (rosbag2 writes one named "rosbag2").
struct Metadata {
  std::string name;
  std::map<std::string, std::string> metadata;
};

// Where a Metadata record is (summary section), so a reader finds it without a scan.
struct MetadataIndex {
  std::uint64_t offset = 0;  // of the record's opcode byte
  std::uint64_t length = 0;  // of the whole record, prefix included
  std::string name;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

}  // namespace fahv::recording
