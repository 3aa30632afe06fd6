#include "config/ros_arguments.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "config/node_identity.hpp"
#include "config/node_parameters.hpp"
#include "config/ros_names.hpp"
#include "config/run_main.hpp"
#include "temp_dir.hpp"

namespace vtt::config {
namespace {

using Args = std::vector<std::string>;

// Exactly what launch_ros's Node action appends for
//   node: {pkg: vtt, exec: vtt_planner, name: planner, namespace: robot1,
//          param: [{from: planner.yaml}, {name: use_sim_time, value: false}],
//          remap: [{from: tube, to: /shared/tube}, {from: "~/debug", to: diagnostics}],
//          ros_args: "--log-level DEBUG", args: "--scenario config/scenario.yaml"}
const Args kLaunchArgs = {"/opt/vtt/lib/vtt/vtt_planner",
                          "--scenario",
                          "config/scenario.yaml",
                          "--ros-args",
                          "--log-level",
                          "DEBUG",
                          "-r",
                          "__node:=planner",
                          "-r",
                          "__ns:=/robot1",
                          "--params-file",
                          "/tmp/launch_params_k2j3l1zq",
                          "-p",
                          "use_sim_time:=false",
                          "-r",
                          "tube:=/shared/tube",
                          "-r",
                          "~/debug:=diagnostics"};

// Expects parse_ros_arguments(args) to throw ArgumentError at `index` mentioning `problem`.
void expect_argument_error(const Args& args, std::size_t index, const std::string& problem) {
  try {
    (void)parse_ros_arguments(args);
    ADD_FAILURE() << "no ArgumentError; expected \"" << problem << '"';
  } catch (const ArgumentError& error) {
    EXPECT_EQ(error.index(), index) << error.what();
    EXPECT_NE(std::string(error.what()).find(problem), std::string::npos)
        << error.what() << " lacks \"" << problem << '"';
  }
}

TEST(RosArguments, ParsesWhatRos2LaunchProduces) {
  const RosArguments args = parse_ros_arguments(kLaunchArgs);
  EXPECT_EQ(args.program_args,
            (Args{"/opt/vtt/lib/vtt/vtt_planner", "--scenario", "config/scenario.yaml"}));
  EXPECT_EQ(args.params_files, (Args{"/tmp/launch_params_k2j3l1zq"}));
  EXPECT_EQ(args.log_level, "debug");
  ASSERT_EQ(args.parameters.size(), 1U);
  EXPECT_EQ(args.parameters[0].parameter.name, "use_sim_time");
  EXPECT_EQ(args.parameters[0].parameter.value, ParameterValue(false));
  EXPECT_EQ(args.parameters[0].parameter.where.file, "command line argument 13");
  ASSERT_EQ(args.remaps.size(), 4U);
  EXPECT_EQ(args.remaps[2].from, "tube");
  EXPECT_EQ(args.remaps[2].to, "/shared/tube");

  const NodeIdentity node("vtt_planner", "/", args);
  EXPECT_EQ(node.name(), "planner");
  EXPECT_EQ(node.name_space(), "/robot1");
  EXPECT_EQ(node.fully_qualified_name(), "/robot1/planner");
  EXPECT_EQ(node.resolve_topic("tube"), "/shared/tube");
  EXPECT_EQ(node.resolve_topic("/robot1/tube"), "/shared/tube");  // same name, same rule
  EXPECT_EQ(node.resolve_topic("/tube"), "/tube");                // a different name
  EXPECT_EQ(node.resolve_topic("~/debug"), "/robot1/diagnostics");
  EXPECT_EQ(node.resolve_topic("pose"), "/robot1/pose");
  EXPECT_EQ(node.resolve_topic("~"), "/robot1/planner");
  EXPECT_EQ(node.dds_topic("pose"), "rt/robot1/pose");
  EXPECT_EQ(node.dds_topic("tube"), "rt/shared/tube");
}

TEST(RosArguments, LongFormsTerminatorAndSeveralSections) {
  const RosArguments args = parse_ros_arguments(Args{"vtt_tracker",
                                                     "--ros-args",
                                                     "--remap",
                                                     "__name:=tracker2",
                                                     "--param",
                                                     "gains:=[1, 2.5]",
                                                     "--disable-rosout-logs",
                                                     "-e",
                                                     "/vtt",
                                                     "--log-level",
                                                     "rcl:=WARN",
                                                     "--",
                                                     "--dds",
                                                     "cyclonedds",
                                                     "--ros-args",
                                                     "-p",
                                                     "tracker2:k0:=4",
                                                     "-p",
                                                     "/**:label:='007'",
                                                     "-p",
                                                     "other:k0:=9",
                                                     "--",
                                                     "--ros-args"});
  EXPECT_EQ(args.program_args, (Args{"vtt_tracker", "--dds", "cyclonedds"}));
  EXPECT_EQ(args.enclave, "/vtt");
  EXPECT_FALSE(args.log_level.has_value());
  ASSERT_EQ(args.logger_levels.size(), 1U);
  EXPECT_EQ(args.logger_levels[0], (std::pair<std::string, std::string>{"rcl", "warn"}));
  ASSERT_EQ(args.parameters.size(), 4U);
  EXPECT_EQ(args.parameters[0].parameter.value, ParameterValue(std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(args.parameters[1].node, "tracker2");
  EXPECT_EQ(args.parameters[2].parameter.value, ParameterValue(std::string("007")));
  EXPECT_EQ(NodeIdentity("tracker", "/", args).fully_qualified_name(), "/tracker2");
}

TEST(RosArguments, ArgcArgvOverloadAndNoRosArguments) {
  const char* const argv[] = {"vtt_plant", "--help"};
  const RosArguments args = parse_ros_arguments(2, argv);
  EXPECT_EQ(args.program_args, (Args{"vtt_plant", "--help"}));
  EXPECT_TRUE(args.remaps.empty());
  const NodeIdentity node("plant", "/", args);
  EXPECT_EQ(node.fully_qualified_name(), "/plant");
  EXPECT_EQ(node.resolve_topic("pose"), "/pose");
  // Outside --ros-args, ROS-looking options belong to the program.
  EXPECT_EQ(parse_ros_arguments(Args{"p", "-p", "x"}).program_args, (Args{"p", "-p", "x"}));
}

TEST(RosArguments, ErrorsNameTheArgument) {
  expect_argument_error({"x", "--ros-args", "-p", "gain"}, 3,
                        "argument 3 \"gain\": expected a parameter NAME:=VALUE (with \":=\")");
  expect_argument_error({"x", "--ros-args", "-p"}, 2, "argument 2 \"-p\": missing value");
  expect_argument_error({"x", "--ros-args", "-p", "gain:="}, 3, "empty value");
  expect_argument_error({"x", "--ros-args", "-p", ":=1"}, 3, "empty name");
  expect_argument_error({"x", "--ros-args", "-p", "a b:=1"}, 3, "parameter names use");
  expect_argument_error({"x", "--ros-args", "-p", "gain:=[1, x]"}, 3,
                        "element 0 is integer, this one is string");
  expect_argument_error({"x", "--ros-args", "-p", "gain:=[1,"}, 3, "malformed YAML");
  expect_argument_error({"x", "--ros-args", "-p", "gain:={a: 1}"}, 3, "got a mapping");
  expect_argument_error({"x", "--ros-args", "--foo"}, 2, "unknown ROS argument");
  expect_argument_error({"x", "--ros-args", "-r", "tube"}, 3, "expected a remap rule");
  expect_argument_error({"x", "--ros-args", "-r", "__ns:=/1bad"}, 3, "starts with a digit");
  expect_argument_error({"x", "--ros-args", "-r", "__node:=a/b"}, 3, "must not contain '/'");
  expect_argument_error({"x", "--ros-args", "-r", "a//b:=c"}, 3, "empty name token");
  expect_argument_error({"x", "--ros-args", "-r", "a:=b c"}, 3, "is not allowed");
  expect_argument_error({"x", "--ros-args", "-r", "a:="}, 3, "empty name after");
  expect_argument_error({"x", "--ros-args", "-r", "rosservice://a:=b"}, 3, "service remaps");
  expect_argument_error({"x", "--ros-args", "--log-level", "loud"}, 3, "unknown log level");
}

TEST(RosArguments, RemapRulesTheRos2Way) {
  const RosArguments args = parse_ros_arguments(
      Args{"x",  "--ros-args",         "-r", "tracker:__node:=t2", "-r", "planner:__node:=p2",
           "-r", "__node:=ignored",    "-r", "__ns:=robot1",       "-r", "tube:=first",
           "-r", "tube:=second",       "-r", "p2:cmd:=/p2_cmd",    "-r", "t2:pose:=/t2_pose",
           "-r", "rostopic://goal:=/g"});
  const NodeIdentity node("planner", "/", args);
  EXPECT_EQ(node.name(), "p2");             // the first rule matching the default name wins
  EXPECT_EQ(node.name_space(), "/robot1");  // a relative namespace is made absolute
  EXPECT_EQ(node.resolve_topic("tube"), "/robot1/first");
  EXPECT_EQ(node.resolve_topic("cmd"), "/p2_cmd");        // node prefix = final name
  EXPECT_EQ(node.resolve_topic("pose"), "/robot1/pose");  // rule for another node
  EXPECT_EQ(node.resolve_topic("goal"), "/g");
  EXPECT_EQ(NodeIdentity("tracker", "/", args).name(), "t2");
  EXPECT_EQ(NodeIdentity("plant", "/", args).name(), "ignored");
}

// What vtt's nodes rely on for several robots on one domain (components/*/..._topics.hpp): the
// robot topics are relative, /diagnostics absolute, and remaps match after expansion.
TEST(RosArguments, RobotTopicsFollowTheNamespaceAsInRcl) {
  const NodeIdentity root("plant", "/", RosArguments{});
  EXPECT_EQ(root.resolve_topic("vtt/pose"), "/vtt/pose");  // default namespace: names unchanged
  EXPECT_EQ(root.dds_topic("vtt/pose"), "rt/vtt/pose");
  EXPECT_EQ(root.resolve_topic("/diagnostics"), "/diagnostics");

  const RosArguments args = parse_ros_arguments(
      Args{"vtt_plant", "--ros-args", "-r", "__ns:=/robot1", "-r", "vtt/cmd:=cmd_in", "-r",
           "/robot1/vtt/tube:=/shared/tube", "-r", "/vtt/pose:=/never", "-r", "~/state:=state",
           "-r", "plant:vtt/debug/ground_truth:=~/truth", "-r", "tracker:vtt/pose:=/t_pose"});
  const NodeIdentity node("plant", "/", args);
  EXPECT_EQ(node.resolve_topic("vtt/pose"), "/robot1/vtt/pose");  // "/vtt/pose" is another name
  EXPECT_EQ(node.dds_topic("vtt/pose"), "rt/robot1/vtt/pose");
  EXPECT_EQ(node.resolve_topic("/diagnostics"), "/diagnostics");
  EXPECT_EQ(node.resolve_topic("vtt/cmd"), "/robot1/cmd_in");  // a relative target, expanded
  EXPECT_EQ(node.resolve_topic("vtt/tube"), "/shared/tube");   // matched by its expanded name
  EXPECT_EQ(node.resolve_topic("/robot1/vtt/tube"), "/shared/tube");
  EXPECT_EQ(node.resolve_topic("~/state"), "/robot1/state");
  EXPECT_EQ(node.resolve_topic("~"), "/robot1/plant");
  EXPECT_EQ(node.resolve_topic("vtt/debug/ground_truth"), "/robot1/plant/truth");
  // Two robots, one executable: the same relative name, two topics.
  const RosArguments robot2 = parse_ros_arguments(Args{"x", "--ros-args", "-r", "__ns:=/robot2"});
  EXPECT_EQ(NodeIdentity("plant", "/", robot2).resolve_topic("vtt/cmd"), "/robot2/vtt/cmd");
}

// rcl_node_init remaps the name first (a prefix names the default name), then the namespace
// with the new name (rcl_remap_node_namespace is given it).
TEST(RosArguments, NamespaceRuleRefersToTheRemappedName) {
  const RosArguments renamed = parse_ros_arguments(
      Args{"x", "--ros-args", "-r", "tracker:__node:=tracker_a", "-r", "tracker_a:__ns:=/robot1"});
  EXPECT_EQ(NodeIdentity("tracker", "/", renamed).fully_qualified_name(), "/robot1/tracker_a");
  const RosArguments old_name = parse_ros_arguments(
      Args{"x", "--ros-args", "-r", "__node:=tracker_a", "-r", "tracker:__ns:=/robot1"});
  EXPECT_EQ(NodeIdentity("tracker", "/", old_name).fully_qualified_name(), "/tracker_a");
  const RosArguments first_wins =
      parse_ros_arguments(Args{"x", "--ros-args", "-r", "__ns:=/a", "-r", "__ns:=/b", "-r",
                               "__node:=n1", "-r", "__node:=n2"});
  EXPECT_EQ(NodeIdentity("tracker", "/", first_wins).fully_qualified_name(), "/a/n1");
}

TEST(RosNames, ExpandsAndValidatesLikeRcl) {
  EXPECT_EQ(expand_topic_name("tube", "planner", "/"), "/tube");
  EXPECT_EQ(expand_topic_name("a/b", "planner", "/ns"), "/ns/a/b");
  EXPECT_EQ(expand_topic_name("/abs", "planner", "/ns"), "/abs");
  EXPECT_EQ(expand_topic_name("~", "planner", "/"), "/planner");
  EXPECT_EQ(expand_topic_name("~/x", "planner", "/ns"), "/ns/planner/x");
  EXPECT_EQ(expand_topic_name("{node}/status", "planner", "/ns"), "/ns/planner/status");
  EXPECT_EQ(expand_topic_name("{ns}/x", "planner", "/ns"), "/ns/x");
  EXPECT_EQ(expand_topic_name("{namespace}/x", "planner", "/"), "/x");
  for (const char* bad : {"", "1abc", "a b", "~x", "a/~", "a/", "/", "a//b", "{foo}/x", "x-y"}) {
    EXPECT_THROW((void)expand_topic_name(bad, "planner", "/"), std::invalid_argument) << bad;
  }
  EXPECT_FALSE(node_name_problem("planner_2"));
  EXPECT_TRUE(node_name_problem("2planner"));
  EXPECT_TRUE(node_name_problem(""));
  EXPECT_FALSE(namespace_problem("/"));
  EXPECT_FALSE(namespace_problem("/a/b_c"));
  EXPECT_TRUE(namespace_problem("a"));
  EXPECT_TRUE(namespace_problem("/a/"));
  EXPECT_THROW(NodeIdentity("bad name", "/", RosArguments{}), std::invalid_argument);
}

TEST(NodeParameters, FilesThenOverridesForThisNodeOnly) {
  const testing::TempDir dir;
  const std::string file = dir.write("planner.yaml",
                                     "/**:\n  ros__parameters:\n    rate_hz: 50\n"
                                     "/robot1/planner:\n  ros__parameters:\n    seed: 1\n"
                                     "    gain: 0.5\n")
                               .string();
  const RosArguments args = parse_ros_arguments(
      Args{"vtt_planner", "--ros-args", "-r", "__node:=planner", "-r", "__ns:=/robot1", "-p",
           "seed:=2", "--params-file", file, "-p", "planner:gain:=0.75", "-p", "tracker:gain:=9.0",
           "-p", "/robot1/*:label:=wild"});
  const NodeIdentity node("vtt_planner", "/", args);
  const ParameterSet p = load_node_parameters(args, node);
  EXPECT_EQ(p.node_name(), "/robot1/planner");
  EXPECT_EQ(p.required<int>("rate_hz"), 50);
  EXPECT_EQ(p.required<int>("seed"), 2);        // -p beats the file, wherever it is
  EXPECT_EQ(p.required<double>("gain"), 0.75);  // prefixed with this node's name
  EXPECT_EQ(p.required<std::string>("label"), "wild");
  EXPECT_EQ(p.find("seed")->where.file, "command line argument 7");
  try {
    (void)p.required<std::string>("seed");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()),
              "command line argument 7: seed: expected a string, got integer 2");
  }
  // A params file that does not exist is a ConfigError naming it.
  const RosArguments missing =
      parse_ros_arguments(Args{"x", "--ros-args", "--params-file", file + ".nope"});
  EXPECT_THROW((void)load_node_parameters(missing, NodeIdentity("x", "/", missing)), ConfigError);
}

TEST(RunMain, TurnsBadInputIntoAMessageAndExitCode) {
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_main("vtt_planner", [] { return 0; }), 0);
  EXPECT_EQ(run_main("vtt_planner",
                     []() -> int {
                       throw ConfigError(SourceLocation{"a.yaml", 3, 4}, "x", "expected a number");
                     }),
            kExitConfigError);
  EXPECT_EQ(run_main("vtt_planner",
                     [] {
                       (void)parse_ros_arguments(Args{"p", "--ros-args", "-p"});
                       return 0;
                     }),
            kExitConfigError);
  EXPECT_EQ(run_main("vtt_planner", []() -> int { throw std::logic_error("bug"); }), kExitFailure);
  const std::string text = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(text.find("vtt_planner: a.yaml:3:4: x: expected a number\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("vtt_planner: argument 2 \"-p\": missing value (try --help)\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("vtt_planner: error: bug\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace vtt::config
