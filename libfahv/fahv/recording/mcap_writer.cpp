#include "fahv/recording/mcap_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <limits>

#include "fahv/recording/byte_io.hpp"
#include "fahv/recording/crc32.hpp"

namespace fahv::recording {
namespace {

// Every record is written as opcode, uint64 length, body: the length is
// patched in from what the body wrote, so no record size is computed by hand.
template <typename Body>
void append_record(Bytes& out, Opcode op, Body&& body) {
  ByteWriter w(out);
  w.put<std::uint8_t>(static_cast<std::uint8_t>(op));
  const std::size_t length_at = w.size();
  w.put<std::uint64_t>(0);
  body(w);
  w.patch<std::uint64_t>(length_at, w.size() - length_at - sizeof(std::uint64_t));
}

// A uint32 byte-length-prefixed field (MCAP maps and arrays), length patched in.
template <typename Body>
void put_prefixed(ByteWriter& w, Body&& body) {
  const std::size_t length_at = w.size();
  w.put<std::uint32_t>(0);
  body();
  w.patch<std::uint32_t>(length_at,
                         static_cast<std::uint32_t>(w.size() - length_at - sizeof(std::uint32_t)));
}

void append_header(Bytes& out, const std::string& profile, const std::string& library) {
  append_record(out, Opcode::header, [&](ByteWriter& w) {
    w.str(profile);
    w.str(library);
  });
}

void append_schema(Bytes& out, const Schema& s) {
  append_record(out, Opcode::schema, [&](ByteWriter& w) {
    w.put<std::uint16_t>(s.id);
    w.str(s.name);
    w.str(s.encoding);
    w.str(s.data);  // uint32 length-prefixed bytes
  });
}

void append_channel(Bytes& out, const Channel& c) {
  append_record(out, Opcode::channel, [&](ByteWriter& w) {
    w.put<std::uint16_t>(c.id);
    w.put<std::uint16_t>(c.schema_id);
    w.str(c.topic);
    w.str(c.message_encoding);
    put_prefixed(w, [&] {
      for (const auto& [k, v] : c.metadata) {
        w.str(k);
        w.str(v);
      }
    });
  });
}

void append_message(Bytes& out, std::uint16_t channel_id, std::uint32_t sequence,
                    std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                    std::span<const std::byte> data) {
  append_record(out, Opcode::message, [&](ByteWriter& w) {
    w.put<std::uint16_t>(channel_id);
    w.put<std::uint32_t>(sequence);
    w.put<std::uint64_t>(log_time_ns);
    w.put<std::uint64_t>(publish_time_ns);
    w.bytes(data.data(), data.size());
  });
}

// The chunk's fields come from its index entry (times, sizes, compression).
void append_chunk(Bytes& out, const ChunkIndex& ci, std::uint32_t uncompressed_crc,
                  const Bytes& compressed) {
  append_record(out, Opcode::chunk, [&](ByteWriter& w) {
    w.put<std::uint64_t>(ci.message_start_time);
    w.put<std::uint64_t>(ci.message_end_time);
    w.put<std::uint64_t>(ci.uncompressed_size);
    w.put<std::uint32_t>(uncompressed_crc);
    w.str(ci.compression);
    w.put<std::uint64_t>(compressed.size());
    w.bytes(compressed.data(), compressed.size());
  });
}

// entries: (log_time, offset) pairs, flattened.
void append_message_index(Bytes& out, std::uint16_t channel,
                          const std::vector<std::uint64_t>& entries) {
  append_record(out, Opcode::message_index, [&](ByteWriter& w) {
    w.put<std::uint16_t>(channel);
    put_prefixed(w, [&] { w.bytes(entries.data(), entries.size() * sizeof(std::uint64_t)); });
  });
}

void append_metadata(Bytes& out, const Metadata& m) {
  append_record(out, Opcode::metadata, [&](ByteWriter& w) {
    w.str(m.name);
    put_prefixed(w, [&] {
      for (const auto& [k, v] : m.metadata) {
        w.str(k);
        w.str(v);
      }
    });
  });
}

void append_metadata_index(Bytes& out, const MetadataIndex& mi) {
  append_record(out, Opcode::metadata_index, [&](ByteWriter& w) {
    w.put<std::uint64_t>(mi.offset);
    w.put<std::uint64_t>(mi.length);
    w.str(mi.name);
  });
}

void append_data_end(Bytes& out, std::uint32_t data_crc) {
  append_record(out, Opcode::data_end, [&](ByteWriter& w) { w.put<std::uint32_t>(data_crc); });
}

void append_statistics(Bytes& out, const Statistics& s) {
  append_record(out, Opcode::statistics, [&](ByteWriter& w) {
    w.put<std::uint64_t>(s.message_count);
    w.put<std::uint16_t>(s.schema_count);
    w.put<std::uint32_t>(s.channel_count);
    w.put<std::uint32_t>(s.attachment_count);
    w.put<std::uint32_t>(s.metadata_count);
    w.put<std::uint32_t>(s.chunk_count);
    w.put<std::uint64_t>(s.message_start_time);
    w.put<std::uint64_t>(s.message_end_time);
    put_prefixed(w, [&] {
      for (const auto& [id, n] : s.channel_message_counts) {
        w.put<std::uint16_t>(id);
        w.put<std::uint64_t>(n);
      }
    });
  });
}

void append_chunk_index(Bytes& out, const ChunkIndex& ci) {
  append_record(out, Opcode::chunk_index, [&](ByteWriter& w) {
    w.put<std::uint64_t>(ci.message_start_time);
    w.put<std::uint64_t>(ci.message_end_time);
    w.put<std::uint64_t>(ci.chunk_start_offset);
    w.put<std::uint64_t>(ci.chunk_length);
    put_prefixed(w, [&] {
      for (const auto& [id, off] : ci.message_index_offsets) {
        w.put<std::uint16_t>(id);
        w.put<std::uint64_t>(off);
      }
    });
    w.put<std::uint64_t>(ci.message_index_length);
    w.str(ci.compression);
    w.put<std::uint64_t>(ci.compressed_size);
    w.put<std::uint64_t>(ci.uncompressed_size);
  });
}

// One group of same-opcode records in the summary section, for its SummaryOffset.
struct SummaryGroup {
  Opcode op;
  std::uint64_t start;  // file offset
  std::uint64_t length;
};

// Appends a group of records (written by `records`) unless `empty`; `base` is
// the file offset of out[0].
template <typename Records>
void append_group(Bytes& out, std::uint64_t base, Opcode op, bool empty,
                  std::vector<SummaryGroup>& groups, Records&& records) {
  if (empty) return;
  const std::uint64_t start = base + out.size();
  records();
  groups.push_back({op, start, base + out.size() - start});
}

void append_summary_offsets(Bytes& out, const std::vector<SummaryGroup>& groups) {
  for (const SummaryGroup& g : groups) {
    append_record(out, Opcode::summary_offset, [&](ByteWriter& w) {
      w.put<std::uint8_t>(static_cast<std::uint8_t>(g.op));
      w.put<std::uint64_t>(g.start);
      w.put<std::uint64_t>(g.length);
    });
  }
}

// The footer's CRC covers the summary section from out[summary_at] up to and
// including the footer's two offsets (MCAP spec), so it is patched in last.
void append_footer(Bytes& out, std::uint64_t summary_start, std::uint64_t summary_offset_start,
                   std::size_t summary_at) {
  append_record(out, Opcode::footer, [&](ByteWriter& w) {
    w.put<std::uint64_t>(summary_start);
    w.put<std::uint64_t>(summary_offset_start);
    w.put<std::uint32_t>(0);  // summary CRC, below
  });
  const std::size_t crc_at = out.size() - sizeof(std::uint32_t);
  ByteWriter(out).patch<std::uint32_t>(crc_at, crc32(out.data() + summary_at, crc_at - summary_at));
}

}  // namespace

McapWriter::McapWriter(std::filesystem::path path, McapWriterOptions options)
    : path_(std::move(path)), options_(std::move(options)) {
  if (options_.chunk_size == 0) options_.chunk_size = 1;
  int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (options_.overwrite ? O_TRUNC : O_EXCL);
  fd_ = ::open(path_.c_str(), flags, 0644);
  if (fd_ < 0) {
    const int err = errno;
    throw McapError(
        "Cannot create the MCAP file '" + path_.string() + "': " + std::strerror(err) +
            (err == EEXIST ? " (set McapWriterOptions::overwrite to replace it)." : "."),
        std::error_code(err, std::generic_category()));
  }
  out_.clear();
  ByteWriter(out_).bytes(kMcapMagic, sizeof kMcapMagic);
  append_header(out_, options_.profile, options_.library);
  try {
    write_out(out_, "the header");
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
  chunk_.reserve(options_.chunk_size + 4096);
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    std::cerr << "fahv::recording::McapWriter: " << e.what() << '\n';
  }
}

void McapWriter::require_open(const char* what) const {
  if (fd_ < 0)
    throw McapError(std::string("Cannot ") + what + ": the MCAP file '" + path_.string() +
                    "' is closed.");
  if (failed_)
    throw McapError(std::string("Cannot ") + what + ": an earlier write to the MCAP file '" +
                    path_.string() + "' failed.");
}

void McapWriter::write_out(const std::vector<std::byte>& bytes, const char* what) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      failed_ = true;
      // Keep what was complete before this write: drop the partial record.
      if (done > 0 && ::ftruncate(fd_, static_cast<off_t>(offset_)) == 0) {
        ::lseek(fd_, static_cast<off_t>(offset_), SEEK_SET);
      }
      throw McapError("Cannot write " + std::string(what) + " (" + std::to_string(bytes.size()) +
                          " bytes at offset " + std::to_string(offset_) + ") to the MCAP file '" +
                          path_.string() + "': " + std::strerror(err) + ".",
                      std::error_code(err, std::generic_category()));
    }
    done += static_cast<std::size_t>(n);
  }
  data_crc_ = crc32_update(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& data) {
  require_open("add a schema");
  if (schemas_.size() >= std::numeric_limits<std::uint16_t>::max() - 1)
    throw McapError("Too many schemas for the MCAP file '" + path_.string() + "'.");
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  out_.clear();
  append_schema(out_, s);
  write_out(out_, "a schema record");
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  require_open("add a channel");
  if (schema_id > schemas_.size())
    throw McapError("Cannot add channel '" + topic + "' to the MCAP file '" + path_.string() +
                    "': schema id " + std::to_string(schema_id) + " was never added.");
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max() - 1)
    throw McapError("Too many channels for the MCAP file '" + path_.string() + "'.");
  Channel c{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding,
            metadata};
  out_.clear();
  append_channel(out_, c);
  write_out(out_, "a channel record");
  channels_.push_back(std::move(c));
  stats_.channel_message_counts[channels_.back().id] = 0;
  return channels_.back().id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::span<const std::byte> data) {
  require_open("write a message");
  if (channel_id == 0 || channel_id > channels_.size())
    throw McapError("Cannot write a message to the MCAP file '" + path_.string() +
                    "': channel id " + std::to_string(channel_id) + " was never added.");
  if (chunk_messages_ > 0 && options_.max_chunk_duration_ns > 0 &&
      log_time_ns >= chunk_start_ + options_.max_chunk_duration_ns)
    flush_chunk();

  const std::uint64_t offset = chunk_.size();
  append_message(chunk_, channel_id, sequence, log_time_ns, publish_time_ns, data);

  auto& idx = chunk_index_[channel_id];
  idx.push_back(log_time_ns);
  idx.push_back(offset);
  if (chunk_messages_ == 0) {
    chunk_start_ = chunk_end_ = log_time_ns;
  } else {
    chunk_start_ = std::min(chunk_start_, log_time_ns);
    chunk_end_ = std::max(chunk_end_, log_time_ns);
  }
  ++chunk_messages_;

  if (stats_.message_count == 0) {
    stats_.message_start_time = stats_.message_end_time = log_time_ns;
  } else {
    stats_.message_start_time = std::min(stats_.message_start_time, log_time_ns);
    stats_.message_end_time = std::max(stats_.message_end_time, log_time_ns);
  }
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];

  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void McapWriter::add_metadata(const std::string& name,
                              const std::map<std::string, std::string>& metadata) {
  require_open("add a metadata record");
  flush_chunk();
  out_.clear();
  append_metadata(out_, Metadata{name, metadata});
  const MetadataIndex index{offset_, out_.size(), name};
  write_out(out_, "a metadata record");
  metadata_indexes_.push_back(index);
  ++stats_.metadata_count;
}

void McapWriter::flush_chunk() {
  require_open("flush a chunk");
  if (chunk_messages_ == 0) return;
  const std::uint32_t crc = crc32(chunk_.data(), chunk_.size());
  compress(options_.compression, options_.compression_level, chunk_, scratch_);

  ChunkIndex ci;
  ci.message_start_time = chunk_start_;
  ci.message_end_time = chunk_end_;
  ci.chunk_start_offset = offset_;
  ci.compression = std::string(compression_name(options_.compression));
  ci.compressed_size = scratch_.size();
  ci.uncompressed_size = chunk_.size();

  out_.clear();
  append_chunk(out_, ci, crc, scratch_);
  ci.chunk_length = out_.size();
  for (const auto& [channel, entries] : chunk_index_) {
    ci.message_index_offsets[channel] = offset_ + out_.size();
    append_message_index(out_, channel, entries);
  }
  ci.message_index_length = out_.size() - ci.chunk_length;

  write_out(out_, "a chunk");
  chunk_indexes_.push_back(std::move(ci));
  ++stats_.chunk_count;
  chunk_.clear();
  for (auto& [channel, entries] : chunk_index_) entries.clear();
  chunk_index_.clear();
  chunk_messages_ = 0;
}

// DataEnd, the summary section (one group per record kind), its SummaryOffset
// records, the Footer and the closing magic, in one write.
void McapWriter::write_summary_and_footer() {
  out_.clear();
  append_data_end(out_, data_crc_);
  const std::uint64_t summary_start = offset_ + out_.size();
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  std::vector<SummaryGroup> groups;
  append_group(out_, offset_, Opcode::schema, schemas_.empty(), groups, [&] {
    for (const auto& s : schemas_) append_schema(out_, s);
  });
  append_group(out_, offset_, Opcode::channel, channels_.empty(), groups, [&] {
    for (const auto& c : channels_) append_channel(out_, c);
  });
  append_group(out_, offset_, Opcode::statistics, false, groups,
               [&] { append_statistics(out_, stats_); });
  append_group(out_, offset_, Opcode::chunk_index, chunk_indexes_.empty(), groups, [&] {
    for (const auto& ci : chunk_indexes_) append_chunk_index(out_, ci);
  });
  append_group(out_, offset_, Opcode::metadata_index, metadata_indexes_.empty(), groups, [&] {
    for (const auto& mi : metadata_indexes_) append_metadata_index(out_, mi);
  });
  const std::uint64_t summary_offset_start = offset_ + out_.size();
  append_summary_offsets(out_, groups);
  append_footer(out_, summary_start, summary_offset_start,
                static_cast<std::size_t>(summary_start - offset_));
  ByteWriter(out_).bytes(kMcapMagic, sizeof kMcapMagic);
  write_out(out_, "the summary and footer");
}

void McapWriter::close() {
  if (fd_ < 0) return;
  if (failed_) {
    ::close(fd_);
    fd_ = -1;
    return;
  }
  try {
    flush_chunk();
    write_summary_and_footer();
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0)
    throw McapError("Cannot close the MCAP file '" + path_.string() + "': " + std::strerror(errno) +
                    ".");
}

}  // namespace fahv::recording
