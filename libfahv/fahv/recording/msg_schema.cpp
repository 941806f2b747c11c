#include "fahv/recording/msg_schema.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "fahv/recording/msg_definition.hpp"

namespace fahv::recording {

std::string read_msg_file(const std::filesystem::path& idl_dir, const std::string& normalized) {
  const auto slash = normalized.find('/');
  const std::filesystem::path file =
      idl_dir / normalized.substr(0, slash) / "msg" / (normalized.substr(slash + 1) + ".msg");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw std::runtime_error("Cannot read the message definition '" + file.string() +
                             "' of type '" + msg_full_name(normalized) + "'.");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string msg_full_name(const std::string& normalized) {
  const auto slash = normalized.find('/');
  return normalized.substr(0, slash) + "/msg/" + normalized.substr(slash + 1);
}

std::filesystem::path default_idl_dir() {
  return FAHV_IDL_DIR;
}

std::string build_ros2msg_schema(const std::filesystem::path& idl_dir, std::string_view type_name) {
  const std::string root = normalize_type_name(type_name, package_of(type_name));
  if (root.find('/') == 0 || package_of(type_name).empty())
    throw std::runtime_error("The type name '" + std::string(type_name) +
                             "' needs a package: pkg/msg/Type.");
  std::string out = read_msg_file(idl_dir, root);
  std::set<std::string> seen{root};
  std::vector<std::string> order;
  // Depth-first over complex fields, in field order.
  auto visit = [&](auto&& self, const std::string& name, const std::string& text) -> void {
    for (const auto& f : parse_msg(msg_full_name(name), text).fields) {
      if (f.primitive != Primitive::none || !seen.insert(f.complex).second) continue;
      order.push_back(f.complex);
      self(self, f.complex, read_msg_file(idl_dir, f.complex));
    }
  };
  visit(visit, root, out);
  for (const auto& dep : order) {
    if (!out.empty() && out.back() != '\n') out += '\n';
    out +=
        std::string(80, '=') + "\nMSG: " + msg_full_name(dep) + "\n" + read_msg_file(idl_dir, dep);
  }
  return out;
}

}  // namespace fahv::recording
