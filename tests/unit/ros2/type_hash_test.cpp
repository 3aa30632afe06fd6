// RIHS01 type hashes: the standard types against the Jazzy values of the interop notes (from
// ROS 2's own generator), and the description JSON's shape for a hand-checkable type.
#include "ros2/interfaces/type_hash.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "ros2/interfaces/msg_spec.hpp"
#include "ros2/interfaces/type_registry.hpp"

namespace vtt::ros2 {
namespace {

// reference/ros2-interop.md, "RIHS01 type hashes (Jazzy)".
const std::vector<std::pair<std::string, std::string>> kJazzyHashes = {
    {"builtin_interfaces/msg/Time",
     "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197"},
    {"std_msgs/msg/Header",
     "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01"},
    {"geometry_msgs/msg/PoseStamped",
     "RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8"},
    {"geometry_msgs/msg/Twist",
     "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a"},
    {"geometry_msgs/msg/TwistStamped",
     "RIHS01_5f0fcd4f81d5d06ad9b4c4c63e3ea51b82d6ae4d0558f1d475229b1121db6f64"},
    {"nav_msgs/msg/Path",
     "RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b"},
    {"visualization_msgs/msg/MarkerArray",
     "RIHS01_86cb8800b6fb05b5eff1abd7a56f62a5641d3ae9a1c29e78e67e704f1d067dcf"},
    {"diagnostic_msgs/msg/DiagnosticArray",
     "RIHS01_5a8a36efb05fb25070fa0fb3810290c0e6cd4862b54a8fb975a1ee8dc55a333e"},
    // rosidl_generator_c's rcl_interfaces/msg/detail/log__description.c (Jazzy)
    {"rcl_interfaces/msg/Log",
     "RIHS01_e28ce254ca8abc06abf92773b74602cdbf116ed34fbaf294fb9f81da9f318eac"},
    {"rmw_dds_common/msg/ParticipantEntitiesInfo",
     "RIHS01_91a0593bacdcc50ea9bdcf849a938b128412cc1ea821245c663bcd26f83c295e"},
};

TEST(TypeHash, StandardTypesEqualRos2Jazzy) {
  for (const auto& [type, expected] : kJazzyHashes) {
    EXPECT_EQ(type_hash(type), expected) << type;
  }
}

TEST(TypeHash, DescriptionJsonOfTimeIsRosidlsCanonicalForm) {
  EXPECT_EQ(type_description_json("builtin_interfaces/msg/Time"),
            "{\"type_description\": {\"type_name\": \"builtin_interfaces/msg/Time\", \"fields\": "
            "[{\"name\": \"sec\", \"type\": {\"type_id\": 6, \"capacity\": 0, \"string_capacity\": "
            "0, \"nested_type_name\": \"\"}}, {\"name\": \"nanosec\", \"type\": {\"type_id\": 7, "
            "\"capacity\": 0, \"string_capacity\": 0, \"nested_type_name\": \"\"}}]}, "
            "\"referenced_type_descriptions\": []}");
}

TEST(TypeHash, ReferencedTypesAreTransitiveAndSortedByName) {
  const std::string json = type_description_json("geometry_msgs/msg/PoseStamped");
  const std::vector<std::string> order = {
      "\"type_name\": \"builtin_interfaces/msg/Time\"",
      "\"type_name\": \"geometry_msgs/msg/Point\"", "\"type_name\": \"geometry_msgs/msg/Pose\"",
      "\"type_name\": \"geometry_msgs/msg/Quaternion\"", "\"type_name\": \"std_msgs/msg/Header\""};
  std::size_t at = json.find("referenced_type_descriptions");
  ASSERT_NE(at, std::string::npos);
  for (const auto& needle : order) {
    const std::size_t next = json.find(needle, at);
    ASSERT_NE(next, std::string::npos) << needle;
    at = next;
  }
}

TEST(TypeHash, FieldTypeIdsFollowFieldTypeMsg) {
  FieldType t;
  t.primitive = Primitive::kFloat64;
  EXPECT_EQ(field_type_id(t), 11);
  t.array = ArrayKind::kFixed;
  EXPECT_EQ(field_type_id(t), 59);
  t.array = ArrayKind::kBounded;
  EXPECT_EQ(field_type_id(t), 107);
  t.array = ArrayKind::kUnbounded;
  EXPECT_EQ(field_type_id(t), 155);
  t = {};
  t.primitive = Primitive::kString;
  t.string_bound = 256;
  EXPECT_EQ(field_type_id(t), 21);
  t = {};
  t.primitive = Primitive::kChar;  // rmw_dds_common/Gid's char[16] is uint8[16] in IDL
  t.array = ArrayKind::kFixed;
  EXPECT_EQ(field_type_id(t), 51);
  t = {};
  t.primitive = Primitive::kByte;
  EXPECT_EQ(field_type_id(t), 16);
  t = {};
  t.primitive = Primitive::kNested;
  t.array = ArrayKind::kUnbounded;
  EXPECT_EQ(field_type_id(t), 145);
}

// Default values are not hashed: descriptions differing only in defaults hash the same, one
// differing in a string bound does not.
TEST(TypeHash, DefaultsAreIgnoredBoundsAreNot) {
  const MessageDefinition with[] = {{"t_msgs/msg/A", "int32 a 5\nstring<=8 b \"x\"\n"}};
  const MessageDefinition without[] = {{"t_msgs/msg/A", "int32 a\nstring<=8 b\n"}};
  const MessageDefinition other_bound[] = {{"t_msgs/msg/A", "int32 a\nstring<=9 b\n"}};
  const TypeRegistry r_with(with), r_without(without), r_other(other_bound);
  EXPECT_EQ(r_with.spec("t_msgs/msg/A").fields[0].default_value, "5");
  EXPECT_EQ(type_hash("t_msgs/msg/A", r_with), type_hash("t_msgs/msg/A", r_without));
  EXPECT_NE(type_hash("t_msgs/msg/A", r_without), type_hash("t_msgs/msg/A", r_other));
  EXPECT_NE(type_description_json("t_msgs/msg/A", r_other).find("\"string_capacity\": 9"),
            std::string::npos);
}

TEST(TypeHash, DanglingReferenceIsRejected) {
  const MessageDefinition dangling[] = {{"t_msgs/msg/A", "Missing m\n"}};
  EXPECT_THROW(TypeRegistry{dangling}, std::out_of_range);
}

TEST(TypeHash, EveryKnownTypeHashesAndVttMsgsAreDistinct) {
  const auto& registry = TypeRegistry::instance();
  std::vector<std::string> hashes;
  for (const auto& type : registry.types()) {
    const std::string hash = type_hash(type);
    EXPECT_EQ(hash.size(), 7U + 64U) << type;
    EXPECT_EQ(hash.substr(0, 7), "RIHS01_") << type;
    for (const auto& other : hashes) {
      EXPECT_NE(hash, other) << type;
    }
    hashes.push_back(hash);
  }
  EXPECT_GE(hashes.size(), 33U);
  EXPECT_EQ(endpoint_user_data("builtin_interfaces/msg/Time"),
            "typehash=RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197;");
}

TEST(TypeHash, UnknownTypeThrows) {
  EXPECT_THROW(type_hash("nope_msgs/msg/Nothing"), std::out_of_range);
}

}  // namespace
}  // namespace vtt::ros2
