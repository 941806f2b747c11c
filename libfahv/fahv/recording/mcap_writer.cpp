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

void put_schema(ByteWriter& w, const Schema& s) {
  w.put<std::uint16_t>(s.id);
  w.str(s.name);
  w.str(s.encoding);
  w.str(s.data);  // uint32 length-prefixed bytes
}

void put_channel(ByteWriter& w, const Channel& c) {
  w.put<std::uint16_t>(c.id);
  w.put<std::uint16_t>(c.schema_id);
  w.str(c.topic);
  w.str(c.message_encoding);
  std::uint32_t n = 0;
  for (const auto& [k, v] : c.metadata) n += static_cast<std::uint32_t>(8 + k.size() + v.size());
  w.put<std::uint32_t>(n);
  for (const auto& [k, v] : c.metadata) {
    w.str(k);
    w.str(v);
  }
}

std::size_t schema_size(const Schema& s) {
  return 2 + 12 + s.name.size() + s.encoding.size() + s.data.size();
}
std::size_t channel_size(const Channel& c) {
  std::size_t n = 4 + 12 + c.topic.size() + c.message_encoding.size();
  for (const auto& [k, v] : c.metadata) n += 8 + k.size() + v.size();
  return n;
}

}  // namespace

void McapWriter::append_record_prefix(std::vector<std::byte>& out, Opcode op,
                                      std::uint64_t length) {
  ByteWriter w(out);
  w.put<std::uint8_t>(static_cast<std::uint8_t>(op));
  w.put<std::uint64_t>(length);
}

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
  ByteWriter w(out_);
  w.bytes(kMcapMagic, sizeof kMcapMagic);
  append_record_prefix(out_, Opcode::header, 8 + options_.profile.size() + options_.library.size());
  w.str(options_.profile);
  w.str(options_.library);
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
  append_record_prefix(out_, Opcode::schema, schema_size(s));
  ByteWriter w(out_);
  put_schema(w, s);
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
  append_record_prefix(out_, Opcode::channel, channel_size(c));
  ByteWriter w(out_);
  put_channel(w, c);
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
  ByteWriter w(chunk_);
  w.put<std::uint8_t>(static_cast<std::uint8_t>(Opcode::message));
  w.put<std::uint64_t>(22 + data.size());
  w.put<std::uint16_t>(channel_id);
  w.put<std::uint32_t>(sequence);
  w.put<std::uint64_t>(log_time_ns);
  w.put<std::uint64_t>(publish_time_ns);
  w.bytes(data.data(), data.size());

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

void McapWriter::flush_chunk() {
  require_open("flush a chunk");
  if (chunk_messages_ == 0) return;
  const std::string_view comp = compression_name(options_.compression);
  const std::uint32_t crc = crc32(chunk_.data(), chunk_.size());
  compress(options_.compression, options_.compression_level, chunk_, scratch_);

  ChunkIndex ci;
  ci.message_start_time = chunk_start_;
  ci.message_end_time = chunk_end_;
  ci.chunk_start_offset = offset_;
  ci.compression = std::string(comp);
  ci.compressed_size = scratch_.size();
  ci.uncompressed_size = chunk_.size();

  out_.clear();
  const std::uint64_t content = 8 + 8 + 8 + 4 + 4 + comp.size() + 8 + scratch_.size();
  append_record_prefix(out_, Opcode::chunk, content);
  ByteWriter w(out_);
  w.put<std::uint64_t>(chunk_start_);
  w.put<std::uint64_t>(chunk_end_);
  w.put<std::uint64_t>(chunk_.size());
  w.put<std::uint32_t>(crc);
  w.str(comp);
  w.put<std::uint64_t>(scratch_.size());
  w.bytes(scratch_.data(), scratch_.size());
  ci.chunk_length = out_.size();

  for (const auto& [channel, entries] : chunk_index_) {
    ci.message_index_offsets[channel] = offset_ + out_.size();
    const std::size_t array_bytes = entries.size() * 8;
    append_record_prefix(out_, Opcode::message_index, 2 + 4 + array_bytes);
    w.put<std::uint16_t>(channel);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(array_bytes));
    w.bytes(entries.data(), array_bytes);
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

void McapWriter::close() {
  if (fd_ < 0) return;
  if (failed_) {
    ::close(fd_);
    fd_ = -1;
    return;
  }
  try {
    flush_chunk();
    out_.clear();
    ByteWriter w(out_);
    append_record_prefix(out_, Opcode::data_end, 4);
    w.put<std::uint32_t>(data_crc_);

    const std::uint64_t summary_start = offset_ + out_.size();
    struct Group {
      Opcode op;
      std::uint64_t start;
      std::uint64_t length;
    };
    std::vector<Group> groups;
    auto begin_group = [&](Opcode op) { groups.push_back({op, offset_ + out_.size(), 0}); };
    auto end_group = [&] { groups.back().length = offset_ + out_.size() - groups.back().start; };

    if (!schemas_.empty()) {
      begin_group(Opcode::schema);
      for (const auto& s : schemas_) {
        append_record_prefix(out_, Opcode::schema, schema_size(s));
        put_schema(w, s);
      }
      end_group();
    }
    if (!channels_.empty()) {
      begin_group(Opcode::channel);
      for (const auto& c : channels_) {
        append_record_prefix(out_, Opcode::channel, channel_size(c));
        put_channel(w, c);
      }
      end_group();
    }
    stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
    stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
    begin_group(Opcode::statistics);
    append_record_prefix(out_, Opcode::statistics,
                         8 + 2 + 4 * 4 + 8 + 8 + 4 + 10 * stats_.channel_message_counts.size());
    w.put<std::uint64_t>(stats_.message_count);
    w.put<std::uint16_t>(stats_.schema_count);
    w.put<std::uint32_t>(stats_.channel_count);
    w.put<std::uint32_t>(stats_.attachment_count);
    w.put<std::uint32_t>(stats_.metadata_count);
    w.put<std::uint32_t>(stats_.chunk_count);
    w.put<std::uint64_t>(stats_.message_start_time);
    w.put<std::uint64_t>(stats_.message_end_time);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(10 * stats_.channel_message_counts.size()));
    for (const auto& [id, n] : stats_.channel_message_counts) {
      w.put<std::uint16_t>(id);
      w.put<std::uint64_t>(n);
    }
    end_group();
    if (!chunk_indexes_.empty()) {
      begin_group(Opcode::chunk_index);
      for (const auto& ci : chunk_indexes_) {
        append_record_prefix(
            out_, Opcode::chunk_index,
            8 * 4 + 4 + 10 * ci.message_index_offsets.size() + 8 + 4 + ci.compression.size() + 16);
        w.put<std::uint64_t>(ci.message_start_time);
        w.put<std::uint64_t>(ci.message_end_time);
        w.put<std::uint64_t>(ci.chunk_start_offset);
        w.put<std::uint64_t>(ci.chunk_length);
        w.put<std::uint32_t>(static_cast<std::uint32_t>(10 * ci.message_index_offsets.size()));
        for (const auto& [id, off] : ci.message_index_offsets) {
          w.put<std::uint16_t>(id);
          w.put<std::uint64_t>(off);
        }
        w.put<std::uint64_t>(ci.message_index_length);
        w.str(ci.compression);
        w.put<std::uint64_t>(ci.compressed_size);
        w.put<std::uint64_t>(ci.uncompressed_size);
      }
      end_group();
    }
    const std::uint64_t summary_offset_start = offset_ + out_.size();
    for (const auto& g : groups) {
      append_record_prefix(out_, Opcode::summary_offset, 17);
      w.put<std::uint8_t>(static_cast<std::uint8_t>(g.op));
      w.put<std::uint64_t>(g.start);
      w.put<std::uint64_t>(g.length);
    }
    append_record_prefix(out_, Opcode::footer, 20);
    w.put<std::uint64_t>(summary_start);
    w.put<std::uint64_t>(summary_offset_start);
    const std::size_t summary_begin_in_buf = summary_start - offset_;
    const std::uint32_t summary_crc =
        crc32(out_.data() + summary_begin_in_buf, out_.size() - summary_begin_in_buf);
    w.put<std::uint32_t>(summary_crc);
    w.bytes(kMcapMagic, sizeof kMcapMagic);
    write_out(out_, "the summary and footer");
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
