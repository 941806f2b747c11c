#pragma once
// RIHS01 type hashes (ROS REP-2011, "type description distribution"), as
// rosidl computes them for a .msg type: the type's description (its fields,
// each with a FieldType id, capacity, string capacity and nested type name;
// default values left out) and those of every type it references, in the
// canonical JSON form, hashed with SHA-256. ROS 2 Jazzy records the hash of a
// topic's type as `topic_type_hash` in each MCAP channel of a bag.
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "fahv/recording/msg_definition.hpp"

namespace fahv::recording {

/// The canonical JSON the hash is taken of (exposed for tests and diagnostics).
/// `types`: every type by normalized name ("pkg/Type"), root and all it references.
std::string type_description_json(const std::map<std::string, MsgDef>& types,
                                  const std::string& root);

/// "RIHS01_" + 64 lowercase hex digits of SHA-256(type_description_json).
std::string rihs01_hash(const std::map<std::string, MsgDef>& types, const std::string& root);

/// The hash of `type_name` ("pkg/msg/Type") from the .msg files under idl_dir
/// (<idl_dir>/<pkg>/msg/<Type>.msg). Throws std::runtime_error naming a missing
/// .msg file or a field type REP-2011 gives no id here (wstring).
std::string rihs01_hash_from_idl(const std::filesystem::path& idl_dir, std::string_view type_name);

}  // namespace fahv::recording
