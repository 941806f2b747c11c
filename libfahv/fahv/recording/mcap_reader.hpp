#pragma once
// McapReader: opens an MCAP file (memory-mapped, read-only). When the file ends
// with a valid Footer and summary (Statistics included) the summary comes from
// there without reading the data section ("summary"). Otherwise the data
// section is scanned record by record ("recovery" when the footer is missing or
// invalid, e.g. a recorder killed with SIGKILL): the scan stops at the first
// incomplete or corrupt record or chunk, and everything before it is used.
// Messages are iterated in file order, chunks decompressed one at a time.
// Not thread-safe; cheap to construct.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "fahv/recording/mcap_records.hpp"
#include "fahv/recording/mcap_writer.hpp"  // McapError

namespace fahv::recording {

struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  std::span<const std::byte> data;
};

enum class SummarySource { summary, scan, recovery };

struct McapSummary {
  std::string profile;
  std::string library;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  Statistics statistics;                                    // counts, time range, chunk count
  std::map<std::string, std::uint32_t> chunk_compressions;  // "zstd"/"lz4"/"" -> chunks
  std::vector<Metadata> metadata;                           // Metadata records, in file order
  SummarySource source = SummarySource::summary;
  std::string recovery_reason;  // why the footer/summary was not used
  std::uint64_t file_size = 0;
  std::uint64_t readable_bytes = 0;  // recovery: end of the last complete record
};

/// The first Metadata record called `name`, or null.
const Metadata* find_metadata(const McapSummary& summary, const std::string& name);

enum class ReadMode { automatic, force_recovery };

class McapReader {
 public:
  explicit McapReader(std::filesystem::path path, ReadMode mode = ReadMode::automatic);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const McapSummary& summary() const { return summary_; }
  const std::filesystem::path& path() const { return path_; }

  // Calls f for every message in file order; the view's data is valid during the call.
  void for_each_message(const std::function<void(const MessageView&)>& f) const;

 private:
  bool read_summary_section(std::string& why);
  void scan(bool build_summary, const std::function<void(const MessageView&)>* f) const;
  std::span<const std::byte> bytes(std::uint64_t offset, std::uint64_t size) const;

  std::filesystem::path path_;
  const std::byte* map_ = nullptr;
  std::uint64_t size_ = 0;
  std::uint64_t data_end_ = 0;  // where scanning stops (summary start or file size)
  mutable McapSummary summary_;
};

}  // namespace fahv::recording
