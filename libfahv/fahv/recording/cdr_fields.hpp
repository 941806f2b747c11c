#pragma once
// Single fields read straight out of serialized CDR messages, without decoding
// the whole message: the recorder reads the stamp of every sample (its MCAP log
// time) and PlantState.status (to see the run's final state). Offsets come from
// the parsed .msg definitions with the XCDR1 rule the CdrFlattener also uses:
// each primitive aligned to its size, counted from the byte after the 4-byte
// encapsulation header.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

#include "fahv/recording/msg_definition.hpp"

namespace fahv::recording {

/// Offset in the CDR body (after the encapsulation header) of the primitive
/// field `path` ("status", "stamp.nanosec") of the root type of `defs`. Throws
/// CdrError naming the type and field when `path` names no primitive scalar
/// field, or when a field before it has no fixed size (string, sequence), so
/// that no single offset exists.
std::size_t fixed_field_offset(const MsgDefinitions& defs, std::string_view path);

/// The builtin_interfaces/Time (int32 sec, uint32 nanosec) that starts a CDR
/// message, in nanoseconds, in the byte order its encapsulation header names;
/// nothing when the message is shorter than header and stamp or sec < 0.
std::optional<std::uint64_t> leading_stamp_ns(std::span<const std::byte> cdr);

/// Where fahv_msgs/msg/PlantState.status is, from the .msg files under idl_dir.
/// Throws std::runtime_error naming the .msg file when it cannot be read.
std::size_t plant_state_status_offset(const std::filesystem::path& idl_dir);

/// The uint8 at `body_offset` of a CDR message (e.g. PlantState.status at
/// plant_state_status_offset()); nothing when the message is too short.
std::optional<std::uint8_t> uint8_at(std::span<const std::byte> cdr, std::size_t body_offset);

}  // namespace fahv::recording
