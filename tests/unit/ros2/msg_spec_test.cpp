// The .msg parser: types, arrays, bounds, constants, defaults, errors with line numbers.
#include "ros2/interfaces/msg_spec.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ros2/interfaces/type_registry.hpp"

namespace vtt::ros2 {
namespace {

TEST(MsgSpec, MarkerHasItsFieldsAndConstants) {
  const MsgSpec& m = TypeRegistry::instance().spec("visualization_msgs/msg/Marker");
  ASSERT_EQ(m.fields.size(), 19U);
  EXPECT_EQ(m.fields[0].name, "header");
  EXPECT_EQ(m.fields[0].type.nested_type, "std_msgs/msg/Header");
  EXPECT_EQ(m.fields[14].name, "uv_coordinates");
  EXPECT_EQ(m.fields[14].type.nested_type, "visualization_msgs/msg/UVCoordinate");
  EXPECT_EQ(m.fields[14].type.array, ArrayKind::kUnbounded);
  EXPECT_EQ(m.constants.size(), 17U);
  EXPECT_EQ(m.constants[1].name, "CUBE");
  EXPECT_EQ(m.constants[1].value, "1");
}

TEST(MsgSpec, GidAndNodeEntitiesInfo) {
  const auto& registry = TypeRegistry::instance();
  const MsgSpec& gid = registry.spec("rmw_dds_common/msg/Gid");
  ASSERT_EQ(gid.fields.size(), 1U);
  EXPECT_EQ(gid.fields[0].type.primitive, Primitive::kChar);
  EXPECT_EQ(gid.fields[0].type.array, ArrayKind::kFixed);
  EXPECT_EQ(gid.fields[0].type.array_size, 16U);
  const MsgSpec& node = registry.spec("rmw_dds_common/msg/NodeEntitiesInfo");
  EXPECT_EQ(node.fields[0].type.primitive, Primitive::kString);
  EXPECT_EQ(node.fields[0].type.string_bound, 256U);
}

TEST(MsgSpec, ArraysBoundsDefaultsAndComments) {
  const MsgSpec s = parse_msg("p/msg/T",
                              "float64[3] a  # fixed\n"
                              "int8[<=4] b [1, 2]\n"
                              "string<=5[<=2] c\n"
                              "string d \"x # not a comment\"\n"
                              "Other[] e\n"
                              "q/Q f\n"
                              "uint8 K = 7 # constant\n"
                              "string g \"a=b\"\n");
  ASSERT_EQ(s.fields.size(), 7U);
  EXPECT_EQ(s.fields[6].default_value, "\"a=b\"");
  EXPECT_EQ(s.fields[0].type.array, ArrayKind::kFixed);
  EXPECT_EQ(s.fields[0].type.array_size, 3U);
  EXPECT_EQ(s.fields[1].type.array, ArrayKind::kBounded);
  EXPECT_EQ(s.fields[1].default_value, "[1, 2]");
  EXPECT_EQ(s.fields[2].type.string_bound, 5U);
  EXPECT_EQ(s.fields[2].type.array_size, 2U);
  EXPECT_EQ(s.fields[3].default_value, "\"x # not a comment\"");
  EXPECT_EQ(s.fields[4].type.nested_type, "p/msg/Other");
  EXPECT_EQ(s.fields[5].type.nested_type, "q/msg/Q");
  ASSERT_EQ(s.constants.size(), 1U);
  EXPECT_EQ(s.constants[0].name, "K");
  EXPECT_EQ(s.constants[0].value, "7");
}

TEST(MsgSpec, EmptyMessageGetsRosidlsPlaceholder) {
  const MsgSpec s = parse_msg("p/msg/Empty", "# nothing\n");
  ASSERT_EQ(s.fields.size(), 1U);
  EXPECT_EQ(s.fields[0].name, "structure_needs_at_least_one_member");
  EXPECT_EQ(s.fields[0].type.primitive, Primitive::kUint8);
}

TEST(MsgSpec, ErrorsNameTypeAndLine) {
  try {
    parse_msg("p/msg/Bad", "int32 a\n\nfloat64[x] b\n");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("p/msg/Bad:3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_msg("p/msg/Bad", "lonely\n"), std::invalid_argument);
  EXPECT_THROW(parse_msg("p/msg/Bad", "int32<=3 a\n"), std::invalid_argument);
  EXPECT_THROW(parse_msg("p/msg/Bad", "string<=0 a\n"), std::invalid_argument);
}

}  // namespace
}  // namespace vtt::ros2
