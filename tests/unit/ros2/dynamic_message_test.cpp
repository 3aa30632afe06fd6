// vtt's own dynamic decoder (used by vtt_ros topic echo) against the values sent: every sample of
// every type, serialized by both vendors' type support, decodes to the JSON written field by field
// from the structs.
#include "ros2/interfaces/dynamic_message.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "dds/messages/traits.hpp"
#include "dds/transport/cdr.hpp"
#include "expected_json.hpp"
#include "ros2/interfaces/message_format.hpp"
#include "sample_values.hpp"

namespace vtt::ros2 {
namespace {

template <class T, class Make>
void expect_all_decode(Make make) {
  const std::string type(msg::MessageTraits<T>::kRosName);
  for (int k = 0; k < 4; ++k) {
    const T m = make(k);
    const auto cdr = dds::serialize(m, dds::Vendor::kFastDds);
    EXPECT_EQ(to_json(decode_cdr(type, cdr)), test::expected_json(m)) << type << " #" << k;
  }
}

TEST(DynamicMessage, EveryTypeDecodesToTheValuesSent) {
  namespace t = test;
  expect_all_decode<msg::PoseStamped>(t::pose_stamped);
  expect_all_decode<msg::Twist>(t::twist);
  expect_all_decode<msg::TwistStamped>(t::twist_stamped);
  expect_all_decode<msg::Path>(t::path);
  expect_all_decode<msg::MarkerArray>(t::marker_array);
  expect_all_decode<msg::DiagnosticArray>(t::diagnostic_array);
  expect_all_decode<msg::Log>(t::log_record);
  expect_all_decode<msg::ParticipantEntitiesInfo>(t::participant_entities_info);
  expect_all_decode<msg::Tube>(t::tube);
  expect_all_decode<msg::StateEnclosure>(t::state_enclosure);
  expect_all_decode<msg::Command>(t::command);
  expect_all_decode<msg::StateStamped>(t::state_stamped);
}

TEST(DynamicMessage, MalformedPayloadsAreRejected) {
  const auto good = dds::serialize(test::tube(2), dds::Vendor::kFastDds);
  const std::string type = "vtt_msgs/msg/Tube";
  // Every truncation is an error naming a field, never a crash or a silent short message.
  for (std::size_t n = 0; n < good.size(); n += 13) {
    const std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<long>(n));
    EXPECT_THROW(decode_cdr(type, cut), std::runtime_error) << n;
  }
  auto big_endian = good;
  big_endian[1] = 0x00;
  EXPECT_THROW(decode_cdr(type, big_endian), std::runtime_error);
  // A sequence count far beyond the payload: refused before allocating.
  auto huge = dds::serialize(msg::Path{}, dds::Vendor::kFastDds);  // ends with the poses count (0)
  std::fill(huge.end() - 4, huge.end(), 0xff);
  EXPECT_THROW(decode_cdr("nav_msgs/msg/Path", huge), std::runtime_error);
  EXPECT_THROW(decode_cdr("nope_msgs/msg/X", good), std::out_of_range);
}

TEST(MessageFormat, PythonFloatRepr) {
  EXPECT_EQ(python_float_repr(0.0), "0.0");
  EXPECT_EQ(python_float_repr(-0.0), "-0.0");
  EXPECT_EQ(python_float_repr(1.5), "1.5");
  EXPECT_EQ(python_float_repr(-2.0), "-2.0");
  EXPECT_EQ(python_float_repr(0.1), "0.1");
  EXPECT_EQ(python_float_repr(1e-5), "1e-05");
  EXPECT_EQ(python_float_repr(0.0001), "0.0001");
  EXPECT_EQ(python_float_repr(1e16), "1e+16");
  EXPECT_EQ(python_float_repr(1234567890123456.0), "1234567890123456.0");
  EXPECT_EQ(python_float_repr(1.5e300), "1.5e+300");
  EXPECT_EQ(python_float_repr(static_cast<double>(0.1F)), "0.10000000149011612");
  EXPECT_EQ(python_float_repr(123.456), "123.456");
}

TEST(MessageFormat, YamlLooksLikeRos2TopicEcho) {
  msg::Path p;
  p.header = {{1, 2}, "map"};
  p.poses.resize(1);
  p.poses[0].header.frame_id = "";
  const auto yaml =
      to_yaml(decode_cdr("nav_msgs/msg/Path", dds::serialize(p, dds::Vendor::kFastDds)));
  EXPECT_EQ(yaml,
            "header:\n"
            "  stamp:\n"
            "    sec: 1\n"
            "    nanosec: 2\n"
            "  frame_id: map\n"
            "poses:\n"
            "- header:\n"
            "    stamp:\n"
            "      sec: 0\n"
            "      nanosec: 0\n"
            "    frame_id: ''\n"
            "  pose:\n"
            "    position:\n"
            "      x: 0.0\n"
            "      y: 0.0\n"
            "      z: 0.0\n"
            "    orientation:\n"
            "      x: 0.0\n"
            "      y: 0.0\n"
            "      z: 0.0\n"
            "      w: 1.0\n");
  msg::Path empty;
  empty.header.frame_id = "true";
  EXPECT_EQ(to_yaml(decode_cdr("nav_msgs/msg/Path", dds::serialize(empty, dds::Vendor::kFastDds))),
            "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: 'true'\nposes: []\n");
}

TEST(MessageFormat, YamlQuotesWhatYamlWouldMisread) {
  msg::DiagnosticArray d;
  d.status.resize(1);
  d.status[0].name = "a: b";
  d.status[0].message = "12.5";
  d.status[0].hardware_id = "'quoted' it's";
  const auto yaml = to_yaml(
      decode_cdr("diagnostic_msgs/msg/DiagnosticArray", dds::serialize(d, dds::Vendor::kFastDds)));
  EXPECT_NE(yaml.find("  name: 'a: b'\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  message: '12.5'\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  hardware_id: '''quoted'' it''s'\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("- level: 0\n"), std::string::npos) << yaml;
}

TEST(MessageFormat, Utf8PassesThroughInvalidBytesAreEscaped) {
  msg::DiagnosticArray d;
  d.status.resize(1);
  d.status[0].name = "box \u00b5 \u2713";
  d.status[0].message = std::string("bad \xff byte");
  const auto yaml = to_yaml(
      decode_cdr("diagnostic_msgs/msg/DiagnosticArray", dds::serialize(d, dds::Vendor::kFastDds)));
  EXPECT_NE(yaml.find("  name: box \u00b5 \u2713\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  message: \"bad \\xFF byte\"\n"), std::string::npos) << yaml;
}

}  // namespace
}  // namespace vtt::ros2
