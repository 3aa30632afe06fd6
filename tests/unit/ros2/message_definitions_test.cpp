// Embedded .msg texts are byte-identical to the files, and the schema text is rosbag2's.
#include "ros2/interfaces/message_definitions.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vtt::ros2 {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot read " + path);
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string reference(const std::string& pkg, const std::string& name) {
  const std::string root = VTT_TEST_IDL_ROOT;
  return read_file(pkg == "vtt_msgs" ? root + "/vtt_msgs/msg/" + name + ".msg"
                                     : root + "/ros2_reference/" + pkg + "/msg/" + name + ".msg");
}

TEST(MessageDefinitions, EmbeddedTextsEqualTheFiles) {
  ASSERT_GE(message_definitions().size(), 33U);
  for (const auto& d : message_definitions()) {
    const std::string type(d.type);
    const std::string pkg = type.substr(0, type.find('/'));
    const std::string name = type.substr(type.rfind('/') + 1);
    EXPECT_EQ(d.text, reference(pkg, name)) << type;
  }
}

TEST(MessageDefinitions, LookupAcceptsBothNameForms) {
  EXPECT_EQ(message_text("std_msgs/Header"), message_text("std_msgs/msg/Header"));
  EXPECT_THROW(message_text("std_msgs/msg/Nope"), std::out_of_range);
  EXPECT_THROW(message_text("/bad"), std::invalid_argument);
  EXPECT_EQ(normalize_type_name("Interval", "vtt_msgs"), "vtt_msgs/msg/Interval");
  EXPECT_THROW(normalize_type_name("Interval"), std::invalid_argument);
  EXPECT_THROW(normalize_type_name("a/srv/B"), std::invalid_argument);
}

TEST(MessageDefinitions, DependenciesAsRosbag2FindsThem) {
  const auto deps = message_text_dependencies(message_text("vtt_msgs/msg/Command"), "vtt_msgs");
  const std::vector<std::string> expected = {"builtin_interfaces/Duration",
                                             "builtin_interfaces/Time", "std_msgs/Header",
                                             "vtt_msgs/TimedStateBox"};
  EXPECT_EQ(deps, expected);
  // Constants and comments are not dependencies; primitives never are.
  EXPECT_TRUE(
      message_text_dependencies("int32 A=1\n# geometry_msgs/Pose p\nstring s\n", "p").empty());
}

// rosbag2: root text, then per dependency (sorted, depth first, each once)
// "\n" + 80 '=' + "\nMSG: pkg/Type\n" + text.
TEST(MessageDefinitions, FullTextOfPoseStampedIsRosbag2s) {
  const std::string rule = "\n" + std::string(80, '=') + "\nMSG: ";
  const std::string expected =
      reference("geometry_msgs", "PoseStamped") + rule + "geometry_msgs/Pose\n" +
      reference("geometry_msgs", "Pose") + rule + "geometry_msgs/Point\n" +
      reference("geometry_msgs", "Point") + rule + "geometry_msgs/Quaternion\n" +
      reference("geometry_msgs", "Quaternion") + rule + "std_msgs/Header\n" +
      reference("std_msgs", "Header") + rule + "builtin_interfaces/Time\n" +
      reference("builtin_interfaces", "Time");
  EXPECT_EQ(full_message_text("geometry_msgs/msg/PoseStamped"), expected);
}

TEST(MessageDefinitions, FullTextWritesSharedDependenciesOnce) {
  const std::string text = full_message_text("vtt_msgs/msg/Tube");
  const std::string once = "MSG: vtt_msgs/Interval\n";
  const auto first = text.find(once);
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(text.find(once, first + 1), std::string::npos);
  EXPECT_NE(text.find("MSG: builtin_interfaces/Time\n"), std::string::npos);
}

}  // namespace
}  // namespace vtt::ros2
