// SHA-256 content hash of a file (hex), for the gains file's provenance.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace fahv::gains {

/// Lower-case hex SHA-256 of the file's bytes; throws std::runtime_error if unreadable.
std::string sha256_file(const std::filesystem::path& file);

/// Lower-case hex SHA-256 of `bytes`.
std::string sha256_text(std::string_view bytes);

}  // namespace fahv::gains
