// The single-field CDR readers: offsets computed from .msg definitions against
// bytes the generated Fast DDS serializer writes, the stamp in both byte
// orders, and the layouts that have no fixed offset.
#include "fahv/recording/cdr_fields.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "fahv/recording/cdr_decoder.hpp"
#include "fahv/recording/msg_schema.hpp"
#include "fahv_msgs/msg/PlantStatePubSubTypes.h"

namespace fahv::recording {
namespace {

std::vector<std::byte> serialized(const fahv_msgs::msg::PlantState& s) {
  fahv_msgs::msg::PlantStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(const_cast<fahv_msgs::msg::PlantState*>(&s), &payload));
  const auto* b = reinterpret_cast<const std::byte*>(payload.data);
  return {b, b + payload.length};
}

TEST(CdrFields, PlantStateStatusOffsetMatchesTheGeneratedSerializer) {
  const std::size_t offset = plant_state_status_offset(default_idl_dir());
  fahv_msgs::msg::PlantState s;
  s.stamp().sec(7);
  s.stamp().nanosec(9);
  s.step(0x0102030405060708ULL);
  s.x().fill(-1.0);
  s.u().fill(-2.0);
  for (const std::uint8_t status : {std::uint8_t{1}, std::uint8_t{2}}) {
    s.status(status);
    const std::vector<std::byte> d = serialized(s);
    // status is the last field: the payload ends right after it.
    EXPECT_EQ(d.size(), 4 + offset + 1);
    ASSERT_EQ(uint8_at(d, offset), status);
  }
  s.status(0);
  EXPECT_EQ(uint8_at(serialized(s), offset), 0);
}

TEST(CdrFields, NestedFieldOffsetsMatchTheGeneratedSerializer) {
  const auto defs =
      parse_ros2msg_schema("fahv_msgs/msg/PlantState",
                           build_ros2msg_schema(default_idl_dir(), "fahv_msgs/msg/PlantState"));
  fahv_msgs::msg::PlantState s;
  s.stamp().nanosec(0xA1B2C3D4U);
  s.step(77);
  const std::vector<std::byte> d = serialized(s);
  const std::size_t nsec = fixed_field_offset(defs, "stamp.nanosec");
  const std::size_t step = fixed_field_offset(defs, "step");
  EXPECT_EQ(fixed_field_offset(defs, "stamp.sec"), 0U);
  ASSERT_LT(4 + nsec + 3, d.size());
  EXPECT_EQ(d[4 + nsec], std::byte{0xD4});
  EXPECT_EQ(d[4 + nsec + 3], std::byte{0xA1});
  ASSERT_LT(4 + step, d.size());
  EXPECT_EQ(d[4 + step], std::byte{77});
}

TEST(CdrFields, LeadingStampOfTheGeneratedSerializer) {
  fahv_msgs::msg::PlantState s;
  s.stamp().sec(12);
  s.stamp().nanosec(345678901U);
  EXPECT_EQ(leading_stamp_ns(serialized(s)), 12345678901ULL);
}

TEST(CdrFields, LeadingStampHonoursTheByteOrderAndRejectsShortOrNegative) {
  // sec = 2, nanosec = 5, big-endian (encapsulation 00 00) and little-endian (00 01).
  const std::vector<std::byte> big{std::byte{0}, std::byte{0}, std::byte{0}, std::byte{0},
                                   std::byte{0}, std::byte{0}, std::byte{0}, std::byte{2},
                                   std::byte{0}, std::byte{0}, std::byte{0}, std::byte{5}};
  const std::vector<std::byte> little{std::byte{0}, std::byte{1}, std::byte{0}, std::byte{0},
                                      std::byte{2}, std::byte{0}, std::byte{0}, std::byte{0},
                                      std::byte{5}, std::byte{0}, std::byte{0}, std::byte{0}};
  EXPECT_EQ(leading_stamp_ns(big), 2000000005ULL);
  EXPECT_EQ(leading_stamp_ns(little), 2000000005ULL);
  EXPECT_EQ(leading_stamp_ns(std::span(little).first(11)), std::nullopt);
  std::vector<std::byte> negative = little;
  negative[7] = std::byte{0x80};  // sec < 0
  EXPECT_EQ(leading_stamp_ns(negative), std::nullopt);
}

TEST(CdrFields, OffsetsFollowXcdr1Alignment) {
  const auto defs = parse_ros2msg_schema(
      "p/msg/Root",
      "uint8 a\n"
      "float64 b\n"
      "uint16[3] c\n"
      "Sub s\n"
      "int32 d\n"
      "================================================================================\n"
      "MSG: p/msg/Sub\n"
      "bool k\n"
      "float32 v\n");
  EXPECT_EQ(fixed_field_offset(defs, "a"), 0U);
  EXPECT_EQ(fixed_field_offset(defs, "b"), 8U);
  EXPECT_EQ(fixed_field_offset(defs, "s.k"), 22U);
  EXPECT_EQ(fixed_field_offset(defs, "s.v"), 24U);
  EXPECT_EQ(fixed_field_offset(defs, "d"), 28U);
}

TEST(CdrFields, NoFixedOffsetAfterAStringOrSequenceAndNoSuchField) {
  const auto defs = parse_ros2msg_schema("p/msg/Root",
                                         "uint8 a\n"
                                         "uint32[] seq\n"
                                         "string name\n"
                                         "uint8 after\n");
  EXPECT_EQ(fixed_field_offset(defs, "a"), 0U);
  EXPECT_THROW(fixed_field_offset(defs, "after"), CdrError);
  EXPECT_THROW(fixed_field_offset(defs, "missing"), CdrError);
  EXPECT_THROW(fixed_field_offset(defs, "seq"), CdrError);
  EXPECT_THROW(fixed_field_offset(defs, "a.b"), CdrError);
  EXPECT_EQ(uint8_at(std::vector<std::byte>(4), 0), std::nullopt);
}

}  // namespace
}  // namespace fahv::recording
