#pragma once
// Decodes CDR messages (XCDR1 little-endian: 4-byte encapsulation header
// 00 01 00 00, each primitive aligned to its size relative to the byte after
// the header) of a parsed ros2msg type into flat named columns.
//
// Column naming (what fahv_bag export writes as the CSV header):
//   nested fields are joined with '.': stamp.sec, stamp.nanosec;
//   a scalar whose comment starts with "[unit]" gets that unit: "t [s]";
//   a fixed array whose comment lists one "name [unit]" per element gets one
//   column per element: "x.h [ft]", "x.V [ft/s]"; otherwise "x.0", "x.1", ...;
//   a uint8/char array whose comment mentions "ASCII" is one text column with
//   trailing NULs removed: "controller [-]";
//   a sequence (bounded or unbounded) is one text column, its values separated
//   by spaces; a string is one text column.
// Numbers keep their type: integers exact, float32/float64 printed with the
// shortest text that reads back to the same value.
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "fahv/recording/msg_definition.hpp"

namespace fahv::recording {

class CdrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using FieldValue = std::variant<std::int64_t, std::uint64_t, float, double, std::string>;

struct Column {
  std::string name;  // "x.h"
  std::string unit;  // "ft" (may be empty)
  std::string header() const { return unit.empty() ? name : name + " [" + unit + "]"; }
};

// Full-precision text of a value (shortest round-trip for floating point).
std::string format_value(const FieldValue& v);

class CdrFlattener {
 public:
  explicit CdrFlattener(MsgDefinitions defs);
  const std::vector<Column>& columns() const { return columns_; }
  // Decodes one message (with its encapsulation header) into one value per column.
  void decode(std::span<const std::byte> cdr, std::vector<FieldValue>& out) const;

 private:
  void build_columns(const MsgDef& def, const std::string& prefix);
  MsgDefinitions defs_;
  std::vector<Column> columns_;
};

}  // namespace fahv::recording
