#pragma once
// Chunk compression for MCAP: "zstd" (zstd frame), "lz4" (LZ4 frame format) or
// "" (none), the names the MCAP spec registers.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fahv::recording {

enum class Compression { none, zstd, lz4 };

// The MCAP name: "", "zstd" or "lz4".
std::string_view compression_name(Compression c);
// Inverse of compression_name; also accepts "none". Throws std::invalid_argument.
Compression parse_compression(std::string_view name);

// Appends the compressed form of `in` to `out` (cleared first). level: zstd
// level (1..19); ignored for lz4 and none. Throws std::runtime_error on failure.
void compress(Compression c, int level, std::span<const std::byte> in, std::vector<std::byte>& out);

// Decompresses into `out` (resized to uncompressed_size). Throws
// std::runtime_error when the data is corrupt or does not have that size.
void decompress(std::string_view compression, std::span<const std::byte> in,
                std::size_t uncompressed_size, std::vector<std::byte>& out);

}  // namespace fahv::recording
