#include "fahv/app/output_path.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <vector>

#include "fahv/config/yaml_reader.hpp"

namespace fahv::app {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& what, const fs::path& path, const std::string& why,
                         const std::string& expected) {
  throw config::ConfigError(what + " '" + path.string() + "': " + why + "; expected " + expected);
}

std::string err_text(int err) {
  return std::strerror(err);
}

// A file created and removed at once in `dir` tells whether it takes new files
// (permissions, a read-only or full file system's inode table).
int probe_folder(const fs::path& dir) {
  std::string name = (dir / ".fahv-write-probe-XXXXXX").string();
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) return errno;
  ::close(fd);
  ::unlink(buf.data());
  return 0;
}

}  // namespace

void require_writable_file(const std::string& what, const fs::path& path, bool may_exist) {
  const std::string expected = "a file path that can be written";
  if (path.empty()) refuse(what, path, "empty", expected);
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (fs::is_directory(st)) refuse(what, path, "is a folder", "a file path (e.g. inside it)");
  if (fs::exists(st)) {
    if (!may_exist) refuse(what, path, "exists (it is never replaced)", "a new file");
    if (!fs::is_regular_file(st)) refuse(what, path, "is not a regular file", expected);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0)
      refuse(what, path, "cannot be opened for writing (" + err_text(errno) + ")", expected);
    ::close(fd);
    return;
  }
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const auto pst = fs::status(parent, ec);
  if (!fs::exists(pst))
    refuse(what, path, "its folder " + parent.string() + " does not exist", expected);
  if (!fs::is_directory(pst)) refuse(what, path, parent.string() + " is not a folder", expected);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) refuse(what, path, "cannot be created (" + err_text(errno) + ")", expected);
  ::close(fd);
  ::unlink(path.c_str());
}

void require_writable_dir(const std::string& what, const fs::path& dir) {
  const std::string expected = "a folder that can be written (created if missing)";
  if (dir.empty()) refuse(what, dir, "empty", expected);
  std::error_code ec;
  fs::path existing = dir;
  while (!fs::exists(fs::status(existing, ec))) {
    if (!existing.has_parent_path() || existing.parent_path() == existing) {
      existing = ".";
      break;
    }
    existing = existing.parent_path();
  }
  if (!fs::is_directory(fs::status(existing, ec))) {
    refuse(what, dir, existing.string() + " is not a folder", expected);
  }
  if (const int err = probe_folder(existing)) {
    refuse(what, dir, existing.string() + " does not take new files (" + err_text(err) + ")",
           expected);
  }
}

}  // namespace fahv::app
