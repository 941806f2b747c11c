#include "fahv/recording/mcap_reader.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <span>
#include <stdexcept>
#include <vector>

#include "fahv/recording/byte_io.hpp"
#include "fahv/recording/compression.hpp"
#include "fahv/recording/crc32.hpp"

namespace fahv::recording {
namespace {

constexpr std::uint64_t kFooterRecord = kRecordPrefix + 20;

Schema parse_schema(ByteReader r) {
  Schema s;
  s.id = r.get<std::uint16_t>("schema.id");
  s.name = r.str("schema.name");
  s.encoding = r.str("schema.encoding");
  s.data = r.str("schema.data");
  return s;
}

Channel parse_channel(ByteReader r) {
  Channel c;
  c.id = r.get<std::uint16_t>("channel.id");
  c.schema_id = r.get<std::uint16_t>("channel.schema_id");
  c.topic = r.str("channel.topic");
  c.message_encoding = r.str("channel.message_encoding");
  ByteReader m(r.take(r.get<std::uint32_t>("channel.metadata"), "channel.metadata"));
  while (m.remaining() > 0) {
    std::string k = m.str("channel.metadata key");
    c.metadata[k] = m.str("channel.metadata value");
  }
  return c;
}

Metadata parse_metadata(ByteReader r) {
  Metadata x;
  x.name = r.str("metadata.name");
  ByteReader m(r.take(r.get<std::uint32_t>("metadata.metadata"), "metadata.metadata"));
  while (m.remaining() > 0) {
    std::string k = m.str("metadata key");
    x.metadata[k] = m.str("metadata value");
  }
  return x;
}

MessageView parse_message(ByteReader r) {
  MessageView v;
  v.channel_id = r.get<std::uint16_t>("message.channel_id");
  v.sequence = r.get<std::uint32_t>("message.sequence");
  v.log_time = r.get<std::uint64_t>("message.log_time");
  v.publish_time = r.get<std::uint64_t>("message.publish_time");
  v.data = r.rest();
  return v;
}

Statistics parse_statistics(ByteReader r) {
  Statistics s;
  s.message_count = r.get<std::uint64_t>("statistics.message_count");
  s.schema_count = r.get<std::uint16_t>("statistics.schema_count");
  s.channel_count = r.get<std::uint32_t>("statistics.channel_count");
  s.attachment_count = r.get<std::uint32_t>("statistics.attachment_count");
  s.metadata_count = r.get<std::uint32_t>("statistics.metadata_count");
  s.chunk_count = r.get<std::uint32_t>("statistics.chunk_count");
  s.message_start_time = r.get<std::uint64_t>("statistics.message_start_time");
  s.message_end_time = r.get<std::uint64_t>("statistics.message_end_time");
  ByteReader m(r.take(r.get<std::uint32_t>("statistics.channel_message_counts"),
                      "statistics.channel_message_counts"));
  while (m.remaining() > 0) {
    const auto id = m.get<std::uint16_t>("channel_message_counts key");
    s.channel_message_counts[id] = m.get<std::uint64_t>("channel_message_counts value");
  }
  return s;
}

std::string parse_chunk_index_compression(ByteReader r) {
  r.take(32, "chunk_index times and offsets");
  r.take(r.get<std::uint32_t>("chunk_index.message_index_offsets"),
         "chunk_index.message_index_offsets");
  r.get<std::uint64_t>("chunk_index.message_index_length");
  return r.str("chunk_index.compression");
}

void count_message(Statistics& s, const MessageView& m) {
  if (s.message_count == 0) {
    s.message_start_time = s.message_end_time = m.log_time;
  } else {
    s.message_start_time = std::min(s.message_start_time, m.log_time);
    s.message_end_time = std::max(s.message_end_time, m.log_time);
  }
  ++s.message_count;
  ++s.channel_message_counts[m.channel_id];
}

// Calls f(opcode, body) for each record of a decompressed chunk, after checking
// that every record's length stays inside the chunk (nothing is delivered from
// a chunk whose framing is broken).
template <typename F>
void for_each_chunk_record(std::span<const std::byte> chunk, F&& f) {
  for (std::size_t q = 0; q < chunk.size();) {
    ByteReader cp(chunk.subspan(q));
    cp.get<std::uint8_t>("opcode");
    const auto clen = cp.get<std::uint64_t>("length");
    if (clen > chunk.size() - q - kRecordPrefix)
      throw std::runtime_error("a record runs past its chunk");
    q += kRecordPrefix + clen;
  }
  for (std::size_t q = 0; q < chunk.size();) {
    ByteReader cp(chunk.subspan(q));
    const auto cop = static_cast<Opcode>(cp.get<std::uint8_t>("opcode"));
    const auto clen = cp.get<std::uint64_t>("length");
    f(cop, ByteReader(chunk.subspan(q + kRecordPrefix, clen)));
    q += kRecordPrefix + clen;
  }
}

// The data-section records, one handler per kind: builds the summary (when
// asked) and hands messages to the caller's function.
class RecordHandlers {
 public:
  RecordHandlers(McapSummary& summary, bool build_summary,
                 const std::function<void(const MessageView&)>* f)
      : s_(summary), build_summary_(build_summary), f_(f) {}

  void header(ByteReader r) {
    if (!build_summary_) return;
    s_.profile = r.str("header.profile");
    s_.library = r.str("header.library");
  }

  void schema(ByteReader r) {
    if (!build_summary_) return;
    Schema x = parse_schema(r);
    s_.schemas[x.id] = x;
  }

  void channel(ByteReader r) {
    if (!build_summary_) return;
    Channel x = parse_channel(r);
    s_.channels[x.id] = x;
  }

  void metadata(ByteReader r) {
    if (build_summary_) s_.metadata.push_back(parse_metadata(r));
  }

  void message(ByteReader r) {
    const MessageView m = parse_message(r);
    if (build_summary_) count_message(s_.statistics, m);
    if (f_ != nullptr) (*f_)(m);
  }

  // Records that may stand alone or inside a chunk; others are skipped.
  void inner(Opcode op, ByteReader r) {
    switch (op) {
      case Opcode::schema:
        schema(r);
        break;
      case Opcode::channel:
        channel(r);
        break;
      case Opcode::message:
        message(r);
        break;
      case Opcode::metadata:
        metadata(r);
        break;
      default:
        break;
    }
  }

  // Throws (std::runtime_error, std::out_of_range) when the chunk is corrupt.
  void chunk(ByteReader r) {
    r.get<std::uint64_t>("chunk.message_start_time");
    r.get<std::uint64_t>("chunk.message_end_time");
    const auto usize = r.get<std::uint64_t>("chunk.uncompressed_size");
    const auto ucrc = r.get<std::uint32_t>("chunk.uncompressed_crc");
    const std::string comp = r.str("chunk.compression");
    const auto csize = r.get<std::uint64_t>("chunk.records");
    decompress(comp, r.take(csize, "chunk.records"), usize, chunk_);
    if (ucrc != 0 && crc32(chunk_.data(), chunk_.size()) != ucrc)
      throw std::runtime_error("chunk CRC mismatch");
    for_each_chunk_record(chunk_,
                          [this](Opcode op, ByteReader inner_record) { inner(op, inner_record); });
    if (build_summary_) {
      ++s_.statistics.chunk_count;
      ++s_.chunk_compressions[comp];
    }
  }

 private:
  McapSummary& s_;
  bool build_summary_;
  const std::function<void(const MessageView&)>* f_;
  std::vector<std::byte> chunk_;  // the decompressed chunk, reused
};

}  // namespace

McapReader::McapReader(std::filesystem::path path, ReadMode mode) : path_(std::move(path)) {
  const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw McapError("Cannot open the MCAP file '" + path_.string() + "': " + std::strerror(errno) +
                    ".");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw McapError("Cannot read the MCAP file '" + path_.string() + "': not a regular file.");
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
  if (size_ > 0) {
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      const int err = errno;
      ::close(fd);
      throw McapError("Cannot map the MCAP file '" + path_.string() + "': " + std::strerror(err) +
                      ".");
    }
    map_ = static_cast<const std::byte*>(p);
  }
  ::close(fd);
  summary_.file_size = size_;
  if (size_ < sizeof kMcapMagic || std::memcmp(map_, kMcapMagic, sizeof kMcapMagic) != 0) {
    if (map_ != nullptr) ::munmap(const_cast<std::byte*>(map_), size_);
    throw McapError("The file '" + path_.string() +
                    "' is not an MCAP file: it does not start with the MCAP magic bytes.");
  }
  try {
    std::string why = "recovery was requested";
    if (mode == ReadMode::automatic && read_summary_section(why)) return;
    data_end_ = size_;
    summary_ = McapSummary{};
    summary_.file_size = size_;
    summary_.source =
        why == "the footer has no summary section" ? SummarySource::scan : SummarySource::recovery;
    summary_.recovery_reason = why;
    scan(true, nullptr);
    data_end_ = summary_.readable_bytes;
  } catch (const std::exception& e) {
    ::munmap(const_cast<std::byte*>(map_), size_);
    map_ = nullptr;
    throw McapError("Cannot read the MCAP file '" + path_.string() + "': " + e.what() + ".");
  }
}

McapReader::~McapReader() {
  if (map_ != nullptr) ::munmap(const_cast<std::byte*>(map_), size_);
}

std::span<const std::byte> McapReader::bytes(std::uint64_t offset, std::uint64_t size) const {
  return {map_ + offset, static_cast<std::size_t>(size)};
}

bool McapReader::read_summary_section(std::string& why) {
  const std::uint64_t min_size = 2 * sizeof kMcapMagic + kFooterRecord;
  if (size_ < min_size) {
    why = "the file is too short to hold a footer";
    return false;
  }
  if (std::memcmp(map_ + size_ - 8, kMcapMagic, 8) != 0) {
    why =
        "the file does not end with the MCAP magic bytes (no footer: the writer did not close it)";
    return false;
  }
  const std::uint64_t footer = size_ - 8 - kFooterRecord;
  ByteReader f(bytes(footer, kFooterRecord));
  if (f.get<std::uint8_t>("footer.opcode") != static_cast<std::uint8_t>(Opcode::footer) ||
      f.get<std::uint64_t>("footer.length") != 20) {
    why = "the record before the trailing magic is not a footer";
    return false;
  }
  const auto summary_start = f.get<std::uint64_t>("footer.summary_start");
  const auto summary_offset_start = f.get<std::uint64_t>("footer.summary_offset_start");
  const auto summary_crc = f.get<std::uint32_t>("footer.summary_crc");
  if (summary_start == 0) {
    why = "the footer has no summary section";
    return false;
  }
  if (summary_start > footer || summary_offset_start > footer) {
    why = "the footer's summary offsets point outside the file";
    return false;
  }
  if (summary_crc != 0 &&
      crc32(map_ + summary_start, footer + kRecordPrefix + 16 - summary_start) != summary_crc) {
    why = "the summary CRC does not match";
    return false;
  }
  const std::uint64_t end = summary_offset_start != 0 ? summary_offset_start : footer;
  bool have_stats = false;
  for (std::uint64_t pos = summary_start; pos < end;) {
    if (pos + kRecordPrefix > end) {
      why = "the summary section ends inside a record";
      return false;
    }
    ByteReader p(bytes(pos, kRecordPrefix));
    const auto op = static_cast<Opcode>(p.get<std::uint8_t>("opcode"));
    const auto len = p.get<std::uint64_t>("length");
    if (len > end - pos - kRecordPrefix) {
      why = "a summary record runs past the summary section";
      return false;
    }
    ByteReader r(bytes(pos + kRecordPrefix, len));
    switch (op) {
      case Opcode::schema: {
        Schema s = parse_schema(r);
        summary_.schemas[s.id] = s;
        break;
      }
      case Opcode::channel: {
        Channel c = parse_channel(r);
        summary_.channels[c.id] = c;
        break;
      }
      case Opcode::statistics:
        summary_.statistics = parse_statistics(r);
        have_stats = true;
        break;
      case Opcode::chunk_index:
        ++summary_.chunk_compressions[parse_chunk_index_compression(r)];
        break;
      case Opcode::metadata_index: {
        const auto at = r.get<std::uint64_t>("metadata_index.offset");
        const auto length = r.get<std::uint64_t>("metadata_index.length");
        if (at < sizeof kMcapMagic || length < kRecordPrefix || at > summary_start ||
            length > summary_start - at) {
          why = "a MetadataIndex points outside the data section";
          summary_ = McapSummary{};
          summary_.file_size = size_;
          return false;
        }
        ByteReader mp(bytes(at, kRecordPrefix));
        if (mp.get<std::uint8_t>("metadata.opcode") !=
                static_cast<std::uint8_t>(Opcode::metadata) ||
            mp.get<std::uint64_t>("metadata.length") != length - kRecordPrefix) {
          why = "a MetadataIndex does not point at a Metadata record";
          summary_ = McapSummary{};
          summary_.file_size = size_;
          return false;
        }
        summary_.metadata.push_back(
            parse_metadata(ByteReader(bytes(at + kRecordPrefix, length - kRecordPrefix))));
        break;
      }
      default:
        break;
    }
    pos += kRecordPrefix + len;
  }
  if (!have_stats) {
    why = "the summary has no Statistics record";
    summary_ = McapSummary{};
    summary_.file_size = size_;
    return false;
  }
  // Header (profile, library).
  ByteReader h(bytes(8, std::min<std::uint64_t>(size_ - 8, kRecordPrefix)));
  if (h.get<std::uint8_t>("header.opcode") == static_cast<std::uint8_t>(Opcode::header)) {
    const auto len = h.get<std::uint64_t>("header.length");
    if (len <= size_ - 8 - kRecordPrefix) {
      ByteReader r(bytes(8 + kRecordPrefix, len));
      summary_.profile = r.str("header.profile");
      summary_.library = r.str("header.library");
    }
  }
  summary_.source = SummarySource::summary;
  summary_.readable_bytes = size_;
  data_end_ = summary_start;
  return true;
}

void McapReader::scan(bool build_summary, const std::function<void(const MessageView&)>* f) const {
  McapSummary& s = summary_;
  RecordHandlers handle(s, build_summary, f);
  std::uint64_t pos = sizeof kMcapMagic;
  std::string stop;
  while (pos < data_end_) {
    if (data_end_ - pos < kRecordPrefix) {
      stop = "the file ends inside a record prefix";
      break;
    }
    ByteReader p(bytes(pos, kRecordPrefix));
    const auto op = static_cast<Opcode>(p.get<std::uint8_t>("opcode"));
    const auto len = p.get<std::uint64_t>("length");
    if (pos == sizeof kMcapMagic && op != Opcode::header) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", static_cast<unsigned>(op));
      throw std::runtime_error(std::string("the first record after the magic bytes (opcode ") +
                               code +
                               ") is not a Header: not an MCAP recording, or damaged "
                               "at its start");
    }
    if (len > data_end_ - pos - kRecordPrefix) {
      stop = "the file ends inside a record";
      break;
    }
    ByteReader r(bytes(pos + kRecordPrefix, len));
    if (op == Opcode::data_end || op == Opcode::footer) {
      pos = data_end_;
      break;
    }
    if (op == Opcode::header) {
      handle.header(r);
    } else if (op == Opcode::chunk) {
      try {
        handle.chunk(r);
      } catch (const std::exception& e) {
        if (s.source == SummarySource::summary) throw;
        stop = std::string("the chunk at offset ") + std::to_string(pos) + " is corrupt (" +
               e.what() + ")";
        break;
      }
    } else {
      handle.inner(op, r);
    }
    pos += kRecordPrefix + len;
  }
  if (pos == sizeof kMcapMagic) {
    throw std::runtime_error("no complete record after the magic bytes (" +
                             (stop.empty() ? std::string("the file ends right after them") : stop) +
                             "): nothing to read");
  }
  if (build_summary) {
    s.readable_bytes = pos;
    s.statistics.schema_count = static_cast<std::uint16_t>(s.schemas.size());
    s.statistics.channel_count = static_cast<std::uint32_t>(s.channels.size());
    if (!stop.empty())
      s.recovery_reason += "; scan stopped at byte " + std::to_string(pos) + ": " + stop;
  }
}

const Metadata* find_metadata(const McapSummary& summary, const std::string& name) {
  for (const Metadata& m : summary.metadata)
    if (m.name == name) return &m;
  return nullptr;
}

void McapReader::for_each_message(const std::function<void(const MessageView&)>& f) const {
  scan(false, &f);
}

}  // namespace fahv::recording
