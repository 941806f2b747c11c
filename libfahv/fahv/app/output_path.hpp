// Whether an output a program was asked for can be written, checked before the
// work starts (a flight, an export), so that a bad path is a usage error up
// front and never a lost result afterwards. Nothing is left behind: a probe
// file is removed again.
#pragma once

#include <filesystem>
#include <string>

namespace fahv::app {

/// Throws config::ConfigError "<what> '<path>': <why>; expected a file path
/// that can be written" unless `path` is an existing regular file that can be
/// opened for writing or can be created in an existing, writable folder.
/// `may_exist` false: an existing file is an error too (for writers that never
/// replace one).
void require_writable_file(const std::string& what, const std::filesystem::path& path,
                           bool may_exist = true);

/// Throws config::ConfigError unless `dir` is a writable folder or can be
/// created (its nearest existing ancestor is a writable folder).
void require_writable_dir(const std::string& what, const std::filesystem::path& dir);

}  // namespace fahv::app
