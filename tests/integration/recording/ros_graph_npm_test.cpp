// ros_discovery_info samples (fahv/transport/ros_graph.hpp) decoded by the
// independent npm CDR reader with the ROS 2 Jazzy definitions of
// rmw_dds_common/msg/ParticipantEntitiesInfo, NodeEntitiesInfo and Gid.
#include <gtest/gtest.h>

#include "fahv/recording/mcap_writer.hpp"
#include "fahv/transport/ros_graph.hpp"
#include "mini_json.hpp"
#include "npm_check.hpp"
#include "test_support.hpp"

namespace fahv::recording::testing {
namespace {

// As in rmw_dds_common (Jazzy), schema text in the ros2msg layout.
const char* kSchema =
    "Gid gid\nNodeEntitiesInfo[] node_entities_info_seq\n"
    "================================================================================\n"
    "MSG: rmw_dds_common/NodeEntitiesInfo\n"
    "string<=256 node_namespace\nstring<=256 node_name\nGid[] reader_gid_seq\nGid[] "
    "writer_gid_seq\n"
    "================================================================================\n"
    "MSG: rmw_dds_common/Gid\nchar[16] data\n";

transport::Gid gid(std::uint8_t first) {
  transport::Gid g{};
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = static_cast<std::uint8_t>(first + i);
  return g;
}

TEST(RosGraphNpm, ParticipantEntitiesInfoDecodesWithTheJazzyDefinitions) {
  require_npm_reader();
  const auto dir = fresh_dir("ros_graph_npm");
  const auto file = dir / "graph.mcap";
  transport::RosNodeEntities node;
  node.node_name = "plant_node";  // 11 bytes with its NUL: the next field needs padding
  node.readers = {gid(1), gid(40)};
  node.writers = {gid(100), gid(120), gid(140)};
  const auto bytes = transport::serialize_participant_entities(gid(200), {node});
  {
    McapWriter w(file);
    const auto s = w.add_schema("rmw_dds_common/msg/ParticipantEntitiesInfo", "ros2msg", kSchema);
    const auto c = w.add_channel(s, "ros_discovery_info", "cdr");
    w.write(c, 1, 1, 1, bytes);
  }
  const CommandResult r = run_node_verifier(file, {"--all"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const Json root = JsonParser(r.out).parse();
  const Json& d = root["topics"]["ros_discovery_info"]["messages"].items.at(0)["data"];
  auto expect_gid = [](const Json& g, std::uint8_t first) {
    ASSERT_EQ(g["data"].items.size(), 16u);
    for (std::size_t i = 0; i < 16; ++i)
      EXPECT_EQ(g["data"].items[i].number(), static_cast<double>(first + i)) << i;
  };
  expect_gid(d["gid"], 200);
  ASSERT_EQ(d["node_entities_info_seq"].items.size(), 1u);
  const Json& n = d["node_entities_info_seq"].items[0];
  EXPECT_EQ(n["node_namespace"].text, "/");
  EXPECT_EQ(n["node_name"].text, "plant_node");
  ASSERT_EQ(n["reader_gid_seq"].items.size(), 2u);
  expect_gid(n["reader_gid_seq"].items[1], 40);
  ASSERT_EQ(n["writer_gid_seq"].items.size(), 3u);
  expect_gid(n["writer_gid_seq"].items[2], 140);
  std::filesystem::remove_all(dir);
}

TEST(RosGraphNpm, NamesLongerThan256AreRefused) {
  transport::RosNodeEntities node;
  node.node_name = std::string(257, 'n');
  EXPECT_THROW(transport::serialize_participant_entities(gid(0), {node}), std::invalid_argument);
}

}  // namespace
}  // namespace fahv::recording::testing
