#pragma once
// Little-endian serialization helpers for MCAP records: an appending writer and
// a bounds-checked reader that throws std::out_of_range naming the field.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fahv::recording {

using Bytes = std::vector<std::byte>;

class ByteWriter {
 public:
  explicit ByteWriter(Bytes& out) : out_(out) {}
  template <typename T>
  void put(T v) {  // T: unsigned integer; host is little-endian (x86-64, aarch64)
    const std::size_t n = out_.size();
    out_.resize(n + sizeof(T));
    std::memcpy(out_.data() + n, &v, sizeof(T));
  }
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::byte*>(data);
    out_.insert(out_.end(), p, p + size);
  }
  void str(std::string_view s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  std::size_t size() const { return out_.size(); }
  // Overwrites a previously reserved little-endian value at `offset`.
  template <typename T>
  void patch(std::size_t offset, T v) {
    std::memcpy(out_.data() + offset, &v, sizeof(T));
  }

 private:
  Bytes& out_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::byte> data) : data_(data) {}
  template <typename T>
  T get(const char* field) {
    need(sizeof(T), field);
    T v{};
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string str(const char* field) {
    const auto n = get<std::uint32_t>(field);
    need(n, field);
    std::string s(reinterpret_cast<const char*>(data_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  std::span<const std::byte> take(std::size_t n, const char* field) {
    need(n, field);
    auto s = data_.subspan(pos_, n);
    pos_ += n;
    return s;
  }
  std::span<const std::byte> rest() { return take(remaining(), "data"); }
  std::size_t remaining() const { return data_.size() - pos_; }
  std::size_t pos() const { return pos_; }

 private:
  void need(std::size_t n, const char* field) const {
    if (n > data_.size() - pos_)
      throw std::out_of_range(std::string("record field '") + field + "' needs " +
                              std::to_string(n) + " bytes but only " +
                              std::to_string(data_.size() - pos_) + " remain");
  }
  std::span<const std::byte> data_;
  std::size_t pos_ = 0;
};

}  // namespace fahv::recording
