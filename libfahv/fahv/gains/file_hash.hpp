// SHA-256 content hash of a file (hex), for the gains file's provenance.
#pragma once

#include <filesystem>
#include <string>

namespace fahv::gains {

/// Lower-case hex SHA-256 of the file's bytes; throws std::runtime_error if unreadable.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace fahv::gains
