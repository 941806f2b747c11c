// RIHS01 type hashes (REP-2011) against hashes published by ROS 2 Jazzy
// (/opt/ros/jazzy/share/<pkg>/msg/<Type>.json, type_hashes[0]), and the
// canonical JSON they are taken of.
#include "fahv/recording/type_hash.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "fahv/recording/msg_definition.hpp"
#include "fahv/recording/msg_schema.hpp"
#include "test_files.hpp"

namespace fahv::recording {
namespace {

std::map<std::string, MsgDef> defs(
    std::initializer_list<std::pair<const char*, const char*>> types) {
  std::map<std::string, MsgDef> out;
  for (const auto& [name, text] : types) {
    MsgDef d = parse_msg(name, text);
    out.emplace(d.name, std::move(d));
  }
  return out;
}

TEST(TypeHash, BuiltinInterfacesTimeMatchesJazzy) {
  const auto types = defs({{"builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec\n"}});
  EXPECT_EQ(rihs01_hash(types, "builtin_interfaces/Time"),
            "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197");
}

TEST(TypeHash, StdMsgsStringMatchesJazzyAndItsJson) {
  const auto types = defs({{"std_msgs/msg/String", "string data\n"}});
  EXPECT_EQ(type_description_json(types, "std_msgs/String"),
            "{\"type_description\": {\"type_name\": \"std_msgs/msg/String\", \"fields\": "
            "[{\"name\": \"data\", \"type\": {\"type_id\": 17, \"capacity\": 0, "
            "\"string_capacity\": 0, \"nested_type_name\": \"\"}}]}, "
            "\"referenced_type_descriptions\": []}");
  EXPECT_EQ(rihs01_hash(types, "std_msgs/String"),
            "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18");
}

// A nested type: Header references Time (referenced_type_descriptions).
TEST(TypeHash, StdMsgsHeaderMatchesJazzy) {
  const auto types =
      defs({{"std_msgs/msg/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"},
            {"builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec\n"}});
  EXPECT_EQ(rihs01_hash(types, "std_msgs/Header"),
            "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01");
}

TEST(TypeHash, ArraysAndBoundsGetTheirFieldTypeIds) {
  const auto types = defs({{"p/msg/A",
                            "float64[9] x\nuint8[<=4] b\nint32[] c\nstring<=8 s\n"
                            "p/B[2] n\n"},
                           {"p/msg/B", ""}});
  const std::string json = type_description_json(types, "p/A");
  // double 11 + 48 (array), uint8 3 + 96 (bounded), int32 6 + 144 (unbounded),
  // bounded string 21, nested 1 + 48; the empty B gets rosidl's placeholder member.
  for (const char* part :
       {"{\"name\": \"x\", \"type\": {\"type_id\": 59, \"capacity\": 9, \"string_capacity\": 0",
        "{\"name\": \"b\", \"type\": {\"type_id\": 99, \"capacity\": 4,",
        "{\"name\": \"c\", \"type\": {\"type_id\": 150, \"capacity\": 0,",
        "{\"name\": \"s\", \"type\": {\"type_id\": 21, \"capacity\": 0, \"string_capacity\": 8,",
        "{\"name\": \"n\", \"type\": {\"type_id\": 49, \"capacity\": 2, \"string_capacity\": 0, "
        "\"nested_type_name\": \"p/msg/B\"}}",
        "\"referenced_type_descriptions\": [{\"type_name\": \"p/msg/B\", \"fields\": [{\"name\": "
        "\"structure_needs_at_least_one_member\", \"type\": {\"type_id\": 3,"}) {
    EXPECT_NE(json.find(part), std::string::npos) << part << "\nin " << json;
  }
}

TEST(TypeHash, FromTheIdlFolderEqualsTheHashOfTheParsedFiles) {
  // Time from idl/ is the ROS 2 one, so its hash is Jazzy's.
  EXPECT_EQ(rihs01_hash_from_idl(default_idl_dir(), "builtin_interfaces/msg/Time"),
            "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197");
  const std::string plant = rihs01_hash_from_idl(default_idl_dir(), "fahv_msgs/msg/PlantState");
  EXPECT_EQ(plant.size(), 7u + 64u);
  EXPECT_EQ(plant.rfind("RIHS01_", 0), 0u);
  EXPECT_NE(plant, rihs01_hash_from_idl(default_idl_dir(), "fahv_msgs/msg/Control"));
  // A changed field changes the hash.
  const auto d = testing::unit_dir("type_hash");
  std::filesystem::create_directories(d / "fahv_msgs" / "msg");
  std::filesystem::create_directories(d / "builtin_interfaces" / "msg");
  std::filesystem::copy_file(default_idl_dir() / "builtin_interfaces" / "msg" / "Time.msg",
                             d / "builtin_interfaces" / "msg" / "Time.msg");
  std::ifstream in(default_idl_dir() / "fahv_msgs" / "msg" / "PlantState.msg");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(d / "fahv_msgs" / "msg" / "PlantState.msg") << text;
  EXPECT_EQ(rihs01_hash_from_idl(d, "fahv_msgs/msg/PlantState"), plant)
      << "comments and the file's place do not matter";
  std::ofstream(d / "fahv_msgs" / "msg" / "PlantState.msg") << text << "uint8 extra\n";
  EXPECT_NE(rihs01_hash_from_idl(d, "fahv_msgs/msg/PlantState"), plant);
  EXPECT_THROW(rihs01_hash_from_idl(d, "fahv_msgs/msg/Missing"), std::runtime_error);
  std::filesystem::remove_all(d);
}

}  // namespace
}  // namespace fahv::recording
