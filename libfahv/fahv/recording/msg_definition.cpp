#include "fahv/recording/msg_definition.hpp"

#include <cctype>
#include <charconv>
#include <functional>
#include <set>

namespace fahv::recording {

std::string_view trim_whitespace(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

namespace {

std::string_view trim(std::string_view s) {
  return trim_whitespace(s);
}

Primitive primitive_of(std::string_view t) {
  static const std::map<std::string_view, Primitive> kTypes = {
      {"bool", Primitive::bool_},      {"byte", Primitive::byte_},
      {"char", Primitive::char_},      {"int8", Primitive::int8},
      {"uint8", Primitive::uint8},     {"int16", Primitive::int16},
      {"uint16", Primitive::uint16},   {"int32", Primitive::int32},
      {"uint32", Primitive::uint32},   {"int64", Primitive::int64},
      {"uint64", Primitive::uint64},   {"float32", Primitive::float32},
      {"float64", Primitive::float64}, {"string", Primitive::string}};
  const auto it = kTypes.find(t);
  return it == kTypes.end() ? Primitive::none : it->second;
}

std::size_t parse_size(std::string_view s, const std::string& where) {
  std::size_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size())
    throw MsgParseError(where + ": '" + std::string(s) + "' is not an array size.");
  return v;
}

}  // namespace

const MsgDef& MsgDefinitions::get(const std::string& name) const {
  const auto it = types.find(name);
  if (it == types.end())
    throw MsgParseError("The message definition of type '" + name + "' is missing.");
  return it->second;
}

std::size_t primitive_size(Primitive p) {
  switch (p) {
    case Primitive::bool_:
    case Primitive::byte_:
    case Primitive::char_:
    case Primitive::int8:
    case Primitive::uint8:
      return 1;
    case Primitive::int16:
    case Primitive::uint16:
      return 2;
    case Primitive::int32:
    case Primitive::uint32:
    case Primitive::float32:
      return 4;
    case Primitive::int64:
    case Primitive::uint64:
    case Primitive::float64:
      return 8;
    case Primitive::string:
    case Primitive::none:
      break;
  }
  return 0;
}

std::string package_of(std::string_view type_name) {
  const auto slash = type_name.find('/');
  return slash == std::string_view::npos ? std::string() : std::string(type_name.substr(0, slash));
}

std::string normalize_type_name(std::string_view name, std::string_view package) {
  if (name == "Header") return "std_msgs/Header";
  const auto first = name.find('/');
  if (first == std::string_view::npos) return std::string(package) + "/" + std::string(name);
  const auto last = name.rfind('/');
  return std::string(name.substr(0, first)) + "/" + std::string(name.substr(last + 1));
}

MsgDef parse_msg(std::string_view type_name, std::string_view text) {
  MsgDef def;
  const std::string pkg = package_of(type_name);
  def.name = normalize_type_name(type_name, pkg);
  std::size_t line_no = 0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++line_no;
    const std::string where =
        "In the definition of '" + std::string(type_name) + "', line " + std::to_string(line_no);
    std::string comment;
    const auto hash = line.find('#');
    if (hash != std::string_view::npos) {
      comment = std::string(trim(line.substr(hash + 1)));
      line = line.substr(0, hash);
    }
    line = trim(line);
    if (line.empty()) continue;
    const auto sp = line.find_first_of(" \t");
    if (sp == std::string_view::npos)
      throw MsgParseError(where + ": a field needs a type and a name.");
    std::string_view type = line.substr(0, sp);
    std::string_view rest = trim(line.substr(sp));
    const auto sp2 = rest.find_first_of(" \t=");
    std::string_view name = rest.substr(0, sp2);
    if (sp2 != std::string_view::npos && trim(rest.substr(sp2)).starts_with('='))
      continue;  // constant
    if (name.find('=') != std::string_view::npos) continue;

    FieldDef f;
    f.name = std::string(name);
    f.comment = std::move(comment);
    if (const auto br = type.find('['); br != std::string_view::npos) {
      if (!type.ends_with(']'))
        throw MsgParseError(where + ": '" + std::string(type) + "' has an unclosed '['.");
      std::string_view inside = type.substr(br + 1, type.size() - br - 2);
      type = type.substr(0, br);
      if (inside.empty()) {
        f.array = ArrayKind::unbounded;
      } else if (inside.starts_with("<=")) {
        f.array = ArrayKind::bounded;
        f.array_size = parse_size(inside.substr(2), where);
      } else {
        f.array = ArrayKind::fixed;
        f.array_size = parse_size(inside, where);
      }
    }
    if (const auto le = type.find("<="); le != std::string_view::npos) {
      f.string_bound = parse_size(type.substr(le + 2), where);  // string<=N
      type = type.substr(0, le);
    }
    if (type == "wstring") throw MsgParseError(where + ": wstring fields are not supported.");
    f.primitive = primitive_of(type);
    if (f.primitive == Primitive::none) f.complex = normalize_type_name(type, pkg);
    def.fields.push_back(std::move(f));
  }
  return def;
}

MsgDefinitions parse_ros2msg_schema(std::string_view root_type, std::string_view schema_text) {
  MsgDefinitions defs;
  defs.root = normalize_type_name(root_type, package_of(root_type));
  // Split into sections at lines made only of '=' (at least 3).
  std::vector<std::string_view> sections;
  std::size_t start = 0;
  std::size_t pos = 0;
  while (pos <= schema_text.size()) {
    const auto nl = schema_text.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? schema_text.size() : nl;
    const std::string_view line = trim(schema_text.substr(pos, end - pos));
    if (line.size() >= 3 && line.find_first_not_of('=') == std::string_view::npos) {
      sections.push_back(schema_text.substr(start, pos - start));
      start = end + 1;
    }
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
  }
  sections.push_back(start <= schema_text.size() ? schema_text.substr(start) : std::string_view());

  defs.types[defs.root] = parse_msg(root_type, sections[0]);
  for (std::size_t i = 1; i < sections.size(); ++i) {
    std::string_view sec = sections[i];
    const auto nl = sec.find('\n');
    const std::string_view head = trim(sec.substr(0, nl));
    if (!head.starts_with("MSG:"))
      throw MsgParseError("Section " + std::to_string(i + 1) + " of the schema of '" +
                          std::string(root_type) + "' does not start with 'MSG: pkg/msg/Type'.");
    const std::string name(trim(head.substr(4)));
    MsgDef d =
        parse_msg(name, nl == std::string_view::npos ? std::string_view() : sec.substr(nl + 1));
    defs.types[d.name] = std::move(d);
  }
  // Every complex field must resolve.
  for (const auto& [n, d] : defs.types)
    for (const auto& f : d.fields)
      if (f.primitive == Primitive::none && defs.types.find(f.complex) == defs.types.end())
        throw MsgParseError("The schema of '" + std::string(root_type) + "' uses type '" +
                            f.complex + "' (field '" + f.name + "' of '" + n +
                            "') but does not define it.");
  // No recursion through complex fields.
  std::set<std::string> visiting;
  std::function<void(const std::string&)> visit = [&](const std::string& t) {
    if (!visiting.insert(t).second)
      throw MsgParseError("The schema of '" + std::string(root_type) + "' is recursive through '" +
                          t + "'.");
    for (const auto& f : defs.types.at(t).fields)
      if (f.primitive == Primitive::none) visit(f.complex);
    visiting.erase(t);
  };
  visit(defs.root);
  return defs;
}

}  // namespace fahv::recording
