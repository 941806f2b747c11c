#include "fahv/recording/type_hash.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "fahv/recording/msg_schema.hpp"

namespace fahv::recording {
namespace {

// type_description_interfaces/msg/FieldType ids.
constexpr int kNestedType = 1;
constexpr int kString = 17;
constexpr int kBoundedString = 21;
// Added to the element id for a fixed array, a bounded and an unbounded sequence.
constexpr int kFixedArrayOffset = 48;
constexpr int kBoundedSequenceOffset = 96;
constexpr int kUnboundedSequenceOffset = 144;

int primitive_id(Primitive p) {
  switch (p) {
    case Primitive::int8:
      return 2;
    case Primitive::uint8:
    case Primitive::char_:  // .msg char is uint8 in rosidl
      return 3;
    case Primitive::int16:
      return 4;
    case Primitive::uint16:
      return 5;
    case Primitive::int32:
      return 6;
    case Primitive::uint32:
      return 7;
    case Primitive::int64:
      return 8;
    case Primitive::uint64:
      return 9;
    case Primitive::float32:
      return 10;
    case Primitive::float64:
      return 11;
    case Primitive::bool_:
      return 15;
    case Primitive::byte_:  // octet
      return 16;
    case Primitive::string:
      return kString;
    case Primitive::none:
      return kNestedType;
  }
  return 0;
}

void json_string(std::ostringstream& o, std::string_view s) {
  o << '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      o << '\\' << c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      o << buf;
    } else {
      o << c;
    }
  }
  o << '"';
}

void field_json(std::ostringstream& o, const FieldDef& f) {
  int id = primitive_id(f.primitive);
  std::size_t string_capacity = 0;
  if (f.primitive == Primitive::string && f.string_bound > 0) {
    id = kBoundedString;
    string_capacity = f.string_bound;
  }
  std::size_t capacity = 0;
  switch (f.array) {
    case ArrayKind::none:
      break;
    case ArrayKind::fixed:
      id += kFixedArrayOffset;
      capacity = f.array_size;
      break;
    case ArrayKind::bounded:
      id += kBoundedSequenceOffset;
      capacity = f.array_size;
      break;
    case ArrayKind::unbounded:
      id += kUnboundedSequenceOffset;
      break;
  }
  o << "{\"name\": ";
  json_string(o, f.name);
  o << ", \"type\": {\"type_id\": " << id << ", \"capacity\": " << capacity
    << ", \"string_capacity\": " << string_capacity << ", \"nested_type_name\": ";
  json_string(o, f.primitive == Primitive::none ? msg_full_name(f.complex) : std::string());
  o << "}}";
}

void type_json(std::ostringstream& o, const MsgDef& def) {
  o << "{\"type_name\": ";
  json_string(o, msg_full_name(def.name));
  o << ", \"fields\": [";
  if (def.fields.empty()) {
    // rosidl gives an empty structure one placeholder member.
    FieldDef dummy;
    dummy.name = "structure_needs_at_least_one_member";
    dummy.primitive = Primitive::uint8;
    field_json(o, dummy);
  }
  for (std::size_t i = 0; i < def.fields.size(); ++i) {
    if (i > 0) o << ", ";
    field_json(o, def.fields[i]);
  }
  o << "]}";
}

const MsgDef& lookup(const std::map<std::string, MsgDef>& types, const std::string& name) {
  const auto it = types.find(name);
  if (it == types.end())
    throw std::runtime_error("Cannot hash a type: the definition of '" + msg_full_name(name) +
                             "' is missing.");
  return it->second;
}

void collect(const std::map<std::string, MsgDef>& types, const std::string& name,
             std::set<std::string>& out) {
  for (const FieldDef& f : lookup(types, name).fields) {
    if (f.primitive == Primitive::none && out.insert(f.complex).second)
      collect(types, f.complex, out);
  }
}

}  // namespace

std::string type_description_json(const std::map<std::string, MsgDef>& types,
                                  const std::string& root) {
  std::set<std::string> referenced;  // sorted by name, as REP-2011 requires
  collect(types, root, referenced);
  referenced.erase(root);
  // "pkg/Type" sorts like "pkg/msg/Type" within one package, but not across
  // packages whose names are prefixes of each other: sort the full names.
  std::set<std::string> by_full_name;
  for (const auto& r : referenced) by_full_name.insert(msg_full_name(r));
  std::ostringstream o;
  o << "{\"type_description\": ";
  type_json(o, lookup(types, root));
  o << ", \"referenced_type_descriptions\": [";
  bool first = true;
  for (const auto& full : by_full_name) {
    const auto msg = full.find("/msg/");
    const std::string normalized = full.substr(0, msg) + "/" + full.substr(msg + 5);
    if (!first) o << ", ";
    first = false;
    type_json(o, lookup(types, normalized));
  }
  o << "]}";
  return o.str();
}

std::string rihs01_hash(const std::map<std::string, MsgDef>& types, const std::string& root) {
  const std::string json = type_description_json(types, root);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(json.data(), json.size(), digest, &length, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed while hashing the type '" + msg_full_name(root) +
                             "'.");
  std::string out = "RIHS01_";
  char hex[3];
  for (unsigned int i = 0; i < length; ++i) {
    std::snprintf(hex, sizeof hex, "%02x", digest[i]);
    out += hex;
  }
  return out;
}

std::string rihs01_hash_from_idl(const std::filesystem::path& idl_dir, std::string_view type_name) {
  const std::string root = normalize_type_name(type_name, package_of(type_name));
  std::map<std::string, MsgDef> types;
  auto load = [&](auto&& self, const std::string& name) -> void {
    if (types.count(name)) return;
    MsgDef def = parse_msg(msg_full_name(name), read_msg_file(idl_dir, name));
    def.name = name;
    const auto fields = def.fields;
    types.emplace(name, std::move(def));
    for (const FieldDef& f : fields)
      if (f.primitive == Primitive::none) self(self, f.complex);
  };
  load(load, root);
  return rihs01_hash(types, root);
}

}  // namespace fahv::recording
