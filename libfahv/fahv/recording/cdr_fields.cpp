#include "fahv/recording/cdr_fields.hpp"

#include <string>

#include "fahv/recording/cdr_decoder.hpp"
#include "fahv/recording/msg_schema.hpp"

namespace fahv::recording {
namespace {

constexpr std::size_t kEncapsulationHeader = 4;

std::size_t aligned(std::size_t offset, std::size_t alignment) {
  return (offset + alignment - 1) / alignment * alignment;
}

// Walks the fields before a target, adding their sizes and padding to `offset`.
struct LayoutWalker {
  const MsgDefinitions& defs;
  std::string root;

  [[noreturn]] void variable(const std::string& field) const {
    throw CdrError("Field '" + field + "' of " + root +
                   " has no fixed size (string or sequence): the fields after it have no fixed "
                   "offset.");
  }

  // Advances `offset` past one element of field `f` (named `field`).
  void skip_element(const FieldDef& f, const std::string& field, std::size_t& offset) const {
    if (f.primitive == Primitive::none) {
      for (const FieldDef& sub : defs.get(f.complex).fields)
        skip(sub, field + "." + sub.name, offset);
      return;
    }
    const std::size_t size = primitive_size(f.primitive);
    if (size == 0) variable(field);
    offset = aligned(offset, size) + size;
  }

  void skip(const FieldDef& f, const std::string& field, std::size_t& offset) const {
    if (f.array != ArrayKind::none && f.array != ArrayKind::fixed) variable(field);
    const std::size_t n = f.array == ArrayKind::fixed ? f.array_size : 1;
    for (std::size_t i = 0; i < n; ++i) skip_element(f, field, offset);
  }
};

}  // namespace

std::size_t fixed_field_offset(const MsgDefinitions& defs, std::string_view path) {
  const LayoutWalker walker{defs, defs.root};
  const MsgDef* def = &defs.get(defs.root);
  std::size_t offset = 0;
  std::string prefix;
  for (;;) {
    const auto dot = path.find('.');
    const std::string_view name = path.substr(0, dot);
    const FieldDef* target = nullptr;
    for (const FieldDef& f : def->fields) {
      if (f.name == name) {
        target = &f;
        break;
      }
      walker.skip(f, prefix + f.name, offset);
    }
    const std::string field = prefix + std::string(name);
    if (target == nullptr)
      throw CdrError("Type " + def->name + " of " + defs.root + " has no field '" + field + "'.");
    if (target->array != ArrayKind::none)
      throw CdrError("Field '" + field + "' of " + defs.root +
                     " is an array: expected a scalar field.");
    if (dot == std::string_view::npos) {
      const std::size_t size = primitive_size(target->primitive);
      if (size == 0)
        throw CdrError("Field '" + field + "' of " + defs.root +
                       " is not a fixed-size primitive: expected an integer, float or bool.");
      return aligned(offset, size);
    }
    if (target->primitive != Primitive::none)
      throw CdrError("Field '" + field + "' of " + defs.root + " is a primitive: '" +
                     std::string(path) + "' expected a nested message.");
    def = &defs.get(target->complex);
    prefix = field + ".";
    path = path.substr(dot + 1);
  }
}

std::optional<std::uint64_t> leading_stamp_ns(std::span<const std::byte> cdr) {
  if (cdr.size() < kEncapsulationHeader + 8) return std::nullopt;
  // Encapsulation byte 1: bit 0 set means little-endian.
  const bool little = (static_cast<unsigned>(cdr[1]) & 1U) != 0;
  auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      const auto b = static_cast<std::uint32_t>(cdr[at + (little ? i : 3 - i)]);
      v |= b << (8 * i);
    }
    return v;
  };
  const auto sec = static_cast<std::int32_t>(u32(kEncapsulationHeader));
  const std::uint32_t nsec = u32(kEncapsulationHeader + 4);
  if (sec < 0) return std::nullopt;
  return static_cast<std::uint64_t>(sec) * 1000000000ULL + nsec;
}

std::size_t plant_state_status_offset(const std::filesystem::path& idl_dir) {
  constexpr std::string_view type = "fahv_msgs/msg/PlantState";
  return fixed_field_offset(parse_ros2msg_schema(type, build_ros2msg_schema(idl_dir, type)),
                            "status");
}

std::optional<std::uint8_t> uint8_at(std::span<const std::byte> cdr, std::size_t body_offset) {
  if (cdr.size() <= kEncapsulationHeader + body_offset) return std::nullopt;
  return static_cast<std::uint8_t>(cdr[kEncapsulationHeader + body_offset]);
}

}  // namespace fahv::recording
