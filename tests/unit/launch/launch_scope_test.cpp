// group, push-ros-namespace and include: what each node ends up with, and the scoping rules of
// ROS 2 launch (a scoped group ends what it sets; an include is not a scope of its own).
#include <gtest/gtest.h>

#include "launch/launch_parser.hpp"
#include "launch_error_text.hpp"
#include "temp_dir.hpp"

namespace vtt::launch {
namespace {

class LaunchScopeTest : public ::testing::Test {
 protected:
  // Writes `text` as main.launch.yaml next to the files the test wrote and parses it.
  LaunchDescription parse(const std::string& text, std::map<std::string, std::string> args = {}) {
    ParseOptions o;
    o.arg_overrides = std::move(args);
    o.packages = {{"vtt", dir_.path()}};
    o.env = [](const std::string&) -> std::optional<std::string> { return std::nullopt; };
    LaunchParser p(dir_.write("main.launch.yaml", text), o);
    return p.parse_file();
  }
  std::string error_of(const std::string& text, std::map<std::string, std::string> args = {}) {
    return launch_error_text([&] { return parse(text, args); });
  }
  std::string main_file() const { return dir_.file("main.launch.yaml"); }

  testing::TempDir dir_;
};

// One robot: what a second robot should cost is one include.
constexpr const char* kRobot = R"yaml(launch:
  - arg: {name: seed, default: "1"}
  - arg: {name: scenario}
  - node:
      exec: vtt_planner
      name: planner
      args: "--scenario $(var scenario) --from $(dirname)"
      param: [{name: seed, value: $(var seed)}]
  - node: {exec: vtt_plant, name: plant, namespace: sim}
)yaml";

TEST_F(LaunchScopeTest, PushRosNamespaceAppliesInsideTheGroupOnly) {
  const LaunchDescription d = parse(R"yaml(launch:
  - group:
      - push-ros-namespace: {namespace: robot1}
      - node: {exec: a, name: n}
      - node: {exec: a, name: m, namespace: sub}
      - node: {exec: a, name: k, namespace: /abs}
      - group:
          children:
            - push_ros_namespace: {namespace: arm/}
            - node: {exec: a, name: n}
  - group: {children: [{push-ros-namespace: {namespace: /robot2}}, {node: {exec: a, name: n}}]}
  - node: {exec: a, name: n}
)yaml");
  ASSERT_EQ(d.nodes.size(), 6U);
  EXPECT_EQ(d.nodes[0].ros_namespace, "/robot1");
  EXPECT_EQ(d.nodes[1].ros_namespace, "/robot1/sub");  // relative: inside the pushed one
  EXPECT_EQ(d.nodes[2].ros_namespace, "/abs");         // absolute: stands alone, as in ROS 2
  EXPECT_EQ(d.nodes[3].ros_namespace, "/robot1/arm");
  EXPECT_EQ(d.nodes[4].ros_namespace, "/robot2");
  EXPECT_EQ(d.nodes[5].ros_namespace, "");  // the groups are over
}

TEST_F(LaunchScopeTest, ScopedGroupEndsItsVariablesUnscopedDoesNot) {
  const LaunchDescription d = parse(R"yaml(launch:
  - let: {name: x, value: outer}
  - group:
      - let: {name: x, value: inner}
      - node: {exec: $(var x)}
  - node: {exec: $(var x)}
  - group:
      scoped: false
      children:
        - let: {name: x, value: leaked}
        - push-ros-namespace: {namespace: r}
  - node: {exec: $(var x)}
)yaml");
  ASSERT_EQ(d.nodes.size(), 3U);
  EXPECT_EQ(d.nodes[0].exec, "inner");
  EXPECT_EQ(d.nodes[1].exec, "outer");
  EXPECT_EQ(d.nodes[2].exec, "leaked");
  EXPECT_EQ(d.nodes[2].ros_namespace, "/r");
  EXPECT_NE(
      error_of("launch:\n  - group: [{let: {name: y, value: v}}]\n  - node: {exec: $(var y)}\n")
          .find(main_file() + ":3:18: exec: $(var y): no launch argument"),
      std::string::npos);
}

TEST_F(LaunchScopeTest, GroupWithoutForwardingSeesOnlyWhatItKeeps) {
  const LaunchDescription d = parse(R"yaml(launch:
  - let: {name: a, value: A}
  - push-ros-namespace: {namespace: outer}
  - group:
      forwarding: false
      keep: [{name: b, value: "$(var a)-kept"}]
      children:
        - node: {exec: "$(var b)", name: n}
)yaml");
  ASSERT_EQ(d.nodes.size(), 1U);
  EXPECT_EQ(d.nodes[0].exec, "A-kept");
  EXPECT_EQ(d.nodes[0].ros_namespace, "");  // ros_namespace is a launch variable in ROS 2
  const std::string hidden = error_of(R"yaml(launch:
  - let: {name: a, value: A}
  - group: {forwarding: false, children: [{node: {exec: $(var a)}}]}
)yaml");
  EXPECT_NE(hidden.find("$(var a)"), std::string::npos) << hidden;
}

TEST_F(LaunchScopeTest, SetEnvInAGroupReachesTheNodesAfterItInTheGroup) {
  const LaunchDescription d = parse(R"yaml(launch:
  - group:
      - node: {exec: before}
      - set_env: {name: ROS_DOMAIN_ID, value: "7"}
      - node: {exec: after, env: [{name: X, value: "1"}]}
  - node: {exec: outside}
)yaml");
  ASSERT_EQ(d.nodes.size(), 3U);
  EXPECT_TRUE(d.nodes[0].env.empty());
  ASSERT_EQ(d.nodes[1].env.size(), 2U);
  EXPECT_EQ(d.nodes[1].env[0].name, "ROS_DOMAIN_ID");  // the scope's first, then the node's
  EXPECT_EQ(d.nodes[1].env[1].name, "X");
  EXPECT_TRUE(d.nodes[2].env.empty());
  EXPECT_TRUE(d.env.empty());
}

TEST_F(LaunchScopeTest, TwoRobotsAreTwoIncludes) {
  dir_.write("robot.launch.yaml", kRobot);
  const LaunchDescription d = parse(R"yaml(launch:
  - arg: {name: scenario, default: s.yaml}
  - group:
      - push-ros-namespace: {namespace: robot1}
      - include:
          file: $(dirname)/robot.launch.yaml
          arg: [{name: scenario, value: $(var scenario)}]
  - group:
      - push-ros-namespace: {namespace: robot2}
      - include: {file: robot.launch.yaml, arg: {scenario: other.yaml, seed: "2"}}
)yaml");
  ASSERT_EQ(d.nodes.size(), 4U);
  const std::string robot = dir_.file("robot.launch.yaml");
  EXPECT_EQ(d.nodes[0].ros_namespace, "/robot1");
  EXPECT_EQ(d.nodes[0].args,
            (std::vector<std::string>{"--scenario", "s.yaml", "--from", dir_.path()}));
  EXPECT_EQ(d.nodes[0].params.at(0).value, "1");  // the included file's default
  EXPECT_EQ(d.nodes[0].where.file, robot);
  EXPECT_EQ(d.nodes[0].where.line, 4);
  EXPECT_EQ(d.nodes[1].ros_namespace, "/robot1/sim");
  EXPECT_EQ(d.nodes[2].ros_namespace, "/robot2");
  EXPECT_EQ(d.nodes[2].args.at(1), "other.yaml");
  EXPECT_EQ(d.nodes[2].params.at(0).value, "2");
  EXPECT_EQ(d.args.count("seed"), 0U);  // each group ended what its include set
}

TEST_F(LaunchScopeTest, IncludeIsNotAScopeAndTheCommandLineReachesIncludedArgs) {
  dir_.write("robot.launch.yaml", kRobot);
  const LaunchDescription d = parse(R"yaml(launch:
  - include: {file: robot.launch.yaml, arg: [{name: scenario, value: s.yaml}]}
  - node: {exec: "x$(var seed)"}
)yaml",
                                    {{"seed", "9"}});
  ASSERT_EQ(d.nodes.size(), 3U);
  EXPECT_EQ(d.nodes[0].params.at(0).value, "9");  // declared only in the included file
  EXPECT_EQ(d.nodes[2].exec, "x9");               // the include's variables stay, as in ROS 2
  EXPECT_EQ(d.args.at("scenario"), "s.yaml");
}

TEST_F(LaunchScopeTest, IncludeErrorsSayWhichFileAndWhereFrom) {
  dir_.write("robot.launch.yaml", kRobot);
  dir_.write("bad.launch.yaml", "launch:\n  - node: {exec: a, respwan: true}\n");
  dir_.write("loop.launch.yaml", "launch:\n  - include: {file: loop.launch.yaml}\n");
  const std::string robot = dir_.file("robot.launch.yaml");
  struct Case {
    std::string text, starts, contains;
  };
  const std::vector<Case> cases = {
      {"launch:\n  - include:\n      file: robot.launch.yaml\n"
       "      arg: [{name: scenario, value: s}, {name: sede, value: 2}]\n",
       main_file() + ":4:12:",
       "argument 'sede' is not declared by robot.launch.yaml (declared: scenario, seed)"},
      {"launch:\n  - include: {file: robot.launch.yaml}\n",
       robot + ":3:10:", "or in the include's 'arg' (included from " + main_file() + ":2:21)"},
      {"launch:\n  - include: {file: bad.launch.yaml}\n",
       dir_.file("bad.launch.yaml") + ":2:21:", "unknown key 'respwan'"},
      {"launch:\n  - include: {file: loop.launch.yaml}\n",
       dir_.file("loop.launch.yaml") + ":2:", "includes itself"},
      {"launch:\n  - include: {file: none.launch.yaml}\n",
       main_file() + ":2:21:", "cannot open launch file"},
      {"launch:\n  - include: {file: x.launch.py}\n",
       main_file() + ":2:21:", "only YAML launch files"},
      {"launch:\n  - include: {file: robot.launch.yaml, args: []}\n",
       main_file() + ":2:", "unknown key 'args'"},
      {"launch:\n  - push-ros-namespace: {namespace: 9robot}\n",
       main_file() + ":2:37:", "invalid namespace '/9robot'"},
      {"launch:\n  - group: {scoped: false, forwarding: false, children: []}\n",
       main_file() + ":2:40:", "needs a scoped group"},
      {"launch:\n  - group: {childs: []}\n", main_file() + ":2:13:", "unknown key 'childs'"},
      {"launch:\n  - group: {children: {node: {exec: a}}}\n",
       main_file() + ":2:23:", "'children' must be a list"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(c.text);
    EXPECT_EQ(msg.rfind(c.starts, 0), 0U) << c.text << "\n" << msg;
    EXPECT_NE(msg.find(c.contains), std::string::npos) << c.text << "\n" << msg;
  }
}

TEST_F(LaunchScopeTest, NodeNamesMayRepeatInOtherNamespacesOnly) {
  dir_.write("robot.launch.yaml", kRobot);
  const std::string twice = error_of(R"yaml(launch:
  - include: {file: robot.launch.yaml, arg: [{name: scenario, value: s}]}
  - include: {file: robot.launch.yaml, arg: [{name: scenario, value: s}]}
)yaml");
  EXPECT_NE(
      twice.find("node name '/planner' already used at " + dir_.file("robot.launch.yaml") + ":4"),
      std::string::npos)
      << twice;
}

}  // namespace
}  // namespace vtt::launch
