// ROS 2 topic-name mapping, vendor selection and command-line options.
#include "dds/transport/topic_name.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "dds/transport/participant_options.hpp"
#include "dds/transport/vendor.hpp"

namespace vtt::dds {
namespace {

TEST(TopicName, RosToDds) {
  EXPECT_EQ(ros_topic_to_dds("/vtt/tube", "n", "/"), "rt/vtt/tube");
  EXPECT_EQ(ros_topic_to_dds("/vtt/tube", "n", "/robot1"), "rt/vtt/tube");
  EXPECT_EQ(ros_topic_to_dds("vtt/tube", "n", "/robot1"), "rt/robot1/vtt/tube");
  EXPECT_EQ(ros_topic_to_dds("tube", "n", ""), "rt/tube");
  EXPECT_EQ(ros_topic_to_dds("tube", "n", "robot1"), "rt/robot1/tube");
  EXPECT_EQ(ros_topic_to_dds("_hidden", "n", "/a/b"), "rt/a/b/_hidden");
  EXPECT_EQ(ros_topic_to_dds("~/status", "tracker", "/r1"), "rt/r1/tracker/status");
}

TEST(TopicName, RejectsInvalidNames) {
  for (const char* bad : {"", "/", "/a//b", "/a/", "/1a", "/a-b", "a b"}) {
    EXPECT_THROW(ros_topic_to_dds(bad, "n", "/"), std::invalid_argument) << bad;
  }
  EXPECT_THROW(check_node_name("9lives"), std::invalid_argument);
  EXPECT_NO_THROW(check_node_name("planner_1"));
  EXPECT_THROW(normalize_namespace("/a/"), std::invalid_argument);
  EXPECT_THROW(normalize_namespace("/9"), std::invalid_argument);
  EXPECT_EQ(normalize_namespace(""), "/");
  EXPECT_EQ(normalize_namespace("r1/x"), "/r1/x");
}

TEST(Vendor, ParsesOwnAndRosNames) {
  EXPECT_EQ(parse_vendor("fastdds"), Vendor::kFastDds);
  EXPECT_EQ(parse_vendor("rmw_fastrtps_cpp"), Vendor::kFastDds);
  EXPECT_EQ(parse_vendor("cyclonedds"), Vendor::kCycloneDds);
  EXPECT_EQ(parse_vendor("rmw_cyclonedds_cpp"), Vendor::kCycloneDds);
  EXPECT_THROW(parse_vendor("connext"), std::invalid_argument);
  EXPECT_EQ(to_string(Vendor::kFastDds), "fastdds");
  EXPECT_EQ(to_string(Vendor::kCycloneDds), "cyclonedds");
}

// setenv is safe here: gtest runs the tests of this binary in one thread.
TEST(Vendor, EnvironmentOrder) {
  ::unsetenv("VTT_DDS_VENDOR");
  ::unsetenv("RMW_IMPLEMENTATION");
  EXPECT_EQ(default_vendor(), Vendor::kCycloneDds);
  ::setenv("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp", 1);
  EXPECT_EQ(default_vendor(), Vendor::kFastDds);
  ::setenv("VTT_DDS_VENDOR", "cyclonedds", 1);
  EXPECT_EQ(default_vendor(), Vendor::kCycloneDds);
  ::setenv("VTT_DDS_VENDOR", "bogus", 1);
  try {
    default_vendor();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("VTT_DDS_VENDOR"), std::string::npos);
  }
  ::unsetenv("VTT_DDS_VENDOR");
  ::unsetenv("RMW_IMPLEMENTATION");
}

TEST(Vendor, ConsumesCommandLine) {
  std::vector<std::string> args{"prog", "--x", "--dds", "fastdds", "y"};
  EXPECT_EQ(consume_vendor_arg(args), Vendor::kFastDds);
  EXPECT_EQ(args, (std::vector<std::string>{"prog", "--x", "y"}));
  args = {"prog", "--dds=cyclonedds"};
  EXPECT_EQ(consume_vendor_arg(args), Vendor::kCycloneDds);
  EXPECT_EQ(args.size(), 1U);
  args = {"prog", "--dds"};
  EXPECT_THROW(consume_vendor_arg(args), std::invalid_argument);
}

TEST(ParticipantOptions, EnvironmentAndArguments) {
  ::setenv("ROS_DOMAIN_ID", "42", 1);
  ::setenv("VTT_DDS_CONFIG", "/cfg/loopback.{vendor}.xml", 1);
  ::setenv("VTT_DDS_VENDOR", "fastdds", 1);
  ParticipantOptions o = participant_options_from_environment("node", "/ns");
  EXPECT_EQ(o.domain_id, 42);
  EXPECT_EQ(o.vendor, Vendor::kFastDds);
  EXPECT_EQ(resolved_config_file(o), "/cfg/loopback.fastdds.xml");
  std::vector<std::string> args{"p", "--domain", "7", "--dds=cyclonedds", "--dds-config", "c.xml"};
  consume_participant_args(args, o);
  EXPECT_EQ(args.size(), 1U);
  EXPECT_EQ(o.domain_id, 7);
  EXPECT_EQ(o.vendor, Vendor::kCycloneDds);
  EXPECT_EQ(resolved_config_file(o), "c.xml");
  args = {"p", "--domain", "233"};
  EXPECT_THROW(consume_participant_args(args, o), std::invalid_argument);
  ::setenv("ROS_DOMAIN_ID", "x", 1);
  EXPECT_THROW(participant_options_from_environment("n"), std::invalid_argument);
  ::unsetenv("ROS_DOMAIN_ID");
  ::unsetenv("VTT_DDS_CONFIG");
  ::unsetenv("VTT_DDS_VENDOR");
}

}  // namespace
}  // namespace vtt::dds
