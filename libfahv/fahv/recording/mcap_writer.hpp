#pragma once
// McapWriter: writes an MCAP file with the ros2 profile (configurable), messages
// batched into compressed chunks, each followed by its MessageIndex records, and
// on close() the DataEnd record, the summary section (Schema, Channel,
// Statistics, ChunkIndex groups), SummaryOffset records, Footer and magic.
//
// Durability: Schema and Channel records are written outside chunks when added;
// every chunk (with its message indexes) goes to the file in one write(2), so a
// writer killed with SIGKILL leaves a file that a streaming reader reads up to
// its last complete chunk. Messages still buffered in the open chunk are lost.
//
// Thread-safety: none. One thread owns a writer (the recorder's).
// Errors: McapError (std::runtime_error) with the path. After a failed write the
// file is truncated back to its last complete record and the writer refuses
// further writes; close() then only closes the descriptor.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "fahv/recording/compression.hpp"
#include "fahv/recording/mcap_records.hpp"

namespace fahv::recording {

class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  McapError(const std::string& what, std::error_code code)
      : std::runtime_error(what), code_(code) {}
  /// The system error behind it (creating or writing the file); empty for a
  /// format or usage error. Lets a program tell a bad path from a failing disk.
  std::error_code code() const { return code_; }

 private:
  std::error_code code_;
};

struct McapWriterOptions {
  std::string profile = "ros2";
  std::string library = "fahvsim-recording 0.1";
  Compression compression = Compression::zstd;
  int compression_level = 1;            // zstd level; 1 is cheap and still ~5x on PlantState
  std::size_t chunk_size = 256 * 1024;  // flush a chunk once its uncompressed records reach this
  std::uint64_t max_chunk_duration_ns =
      0;  // also flush when a message is this much later than the chunk's first (0: off)
  bool overwrite = false;  // false: refuse to replace an existing file
};

class McapWriter {
 public:
  McapWriter(std::filesystem::path path, McapWriterOptions options = {});
  ~McapWriter();  // close(); errors are printed to stderr (call close() to get them as exceptions)
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Returns the new schema id (1, 2, ...). encoding e.g. "ros2msg".
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  // Returns the new channel id (1, 2, ...). schema_id 0 means no schema.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // data: the serialized message (for cdr, with its 4-byte encapsulation header).
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, std::span<const std::byte> data);
  // Writes a Metadata record outside any chunk, after the open chunk (flushed
  // first), so it lands in the file at once; a MetadataIndex for it goes into
  // the summary.
  void add_metadata(const std::string& name, const std::map<std::string, std::string>& metadata);
  // Writes the open chunk (if it holds any message) and its message indexes.
  void flush_chunk();
  // Writes the rest of the file. Idempotent.
  void close();

  const std::filesystem::path& path() const { return path_; }
  const Statistics& statistics() const { return stats_; }
  const std::vector<Schema>& schemas() const { return schemas_; }
  const std::vector<Channel>& channels() const { return channels_; }

 private:
  void write_out(const std::vector<std::byte>& bytes, const char* what);
  void write_summary_and_footer();
  void require_open(const char* what) const;

  std::filesystem::path path_;
  McapWriterOptions options_;
  int fd_ = -1;
  bool failed_ = false;
  std::uint64_t offset_ = 0;    // bytes in the file (all complete records)
  std::uint32_t data_crc_ = 0;  // CRC of everything written before DataEnd

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  Statistics stats_;

  // The open chunk.
  std::vector<std::byte> chunk_;  // uncompressed records
  std::map<std::uint16_t, std::vector<std::uint64_t>>
      chunk_index_;  // channel -> (log_time, offset) pairs
  std::uint64_t chunk_start_ = 0;
  std::uint64_t chunk_end_ = 0;
  std::size_t chunk_messages_ = 0;
  std::vector<std::byte> scratch_;  // compressed chunk
  std::vector<std::byte> out_;      // assembled output
};

}  // namespace fahv::recording
