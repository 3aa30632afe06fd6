#include "launch/command_line.hpp"

#include <gtest/gtest.h>

namespace vtt::launch {
namespace {

TEST(CommandLine, RosArgumentsInRos2Order) {
  NodeDescription n;
  n.exec = "vtt_planner";
  n.name = "planner";
  n.ros_namespace = "/vtt";
  n.args = {"--scenario", "s.yaml"};
  n.param_files = {"/c/planner.yaml"};
  n.params = {{"rate", "10"}};
  n.remaps = {{"tube", "/x/tube"}};
  n.dds = "cyclonedds";
  n.env = {{"X", "1"}};
  const ChildCommand c = build_command(n, 3, "/bin/vtt_planner", {{"G", "g"}});
  EXPECT_EQ(c.label, "planner-3");
  EXPECT_EQ(c.argv, (std::vector<std::string>{
                        "/bin/vtt_planner", "--scenario", "s.yaml", "--dds", "cyclonedds",
                        "--ros-args", "-r", "__node:=planner", "-r", "__ns:=/vtt", "--params-file",
                        "/c/planner.yaml", "-p", "rate:=10", "-r", "tube:=/x/tube"}));
  ASSERT_EQ(c.env.size(), 3U);
  EXPECT_EQ(c.env[0].name, "G");
  EXPECT_EQ(c.env[1].name, "X");
  EXPECT_EQ(c.env[2].name, "VTT_DDS_VENDOR");
  EXPECT_EQ(c.env[2].value, "cyclonedds");
}

TEST(CommandLine, NoRosArgsWithoutRosSettingsAndLabelFromExec) {
  NodeDescription n;
  n.exec = "tools/my_tool";
  n.launch_prefix = {"valgrind", "-q"};
  const ChildCommand c = build_command(n, 1, "/abs/my_tool", {});
  EXPECT_EQ(c.label, "my_tool-1");
  EXPECT_EQ(c.argv, (std::vector<std::string>{"valgrind", "-q", "/abs/my_tool"}));
  EXPECT_TRUE(c.env.empty());
}

TEST(CommandLine, ShellQuoting) {
  EXPECT_EQ(shell_quote("plain/path-1.yaml"), "plain/path-1.yaml");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote(""), "''");
  ChildCommand c{"x-1", {"/bin/x", "a b"}, {{"V", "1 2"}}};
  EXPECT_EQ(format_command(c), "V='1 2' /bin/x 'a b'");
}

}  // namespace
}  // namespace vtt::launch
