#include "launch/launch_parser.hpp"

#include <gtest/gtest.h>

#include "launch_error_text.hpp"

namespace vtt::launch {
namespace {

LaunchDescription parse(const std::string& text, std::map<std::string, std::string> args = {}) {
  ParseOptions o;
  o.arg_overrides = std::move(args);
  o.packages = {{"vtt", "/share/vtt"}};
  o.env = [](const std::string&) -> std::optional<std::string> { return std::nullopt; };
  LaunchParser p("/b/test.launch.yaml", o);
  return p.parse_text(text);
}

// The message of the LaunchError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text, std::map<std::string, std::string> args = {}) {
  return launch_error_text([&] { return parse(text, args); });
}

const char* const kFull = R"(launch:
  - arg: {name: dds, default: fastdds}
  - arg: {name: rate, default: "10"}
  - let: {name: cfg, value: $(find-pkg-share vtt)/config}
  - set_env: {name: A, value: b}
  - node:
      pkg: vtt
      exec: vtt_planner
      name: planner
      namespace: robot
      args: "--scenario '$(var cfg)/s 1.yaml' -v"
      param:
        - {from: $(var cfg)/planner.yaml}
        - {name: rate, value: $(var rate)}
        - {name: frame, value: "map"}
        - {name: gains, value: [1.0, 2.5]}
        - name: limits
          param: [{name: v_max, value: 2.0}]
      remap: [{from: /tube, to: /vtt/tube}]
      env: [{name: X, value: "1"}]
      respawn: true
      respawn_delay: 0.5
      respawn_max_retries: 3
      output: log
      dds: $(var dds)
  - node: {exec: vtt_plant, on_exit: shutdown, if: "true"}
  - node: {exec: never, unless: "true"}
)";

TEST(LaunchParser, ReadsEveryAttribute) {
  const LaunchDescription d = parse(kFull, {{"dds", "cyclonedds"}});
  ASSERT_EQ(d.nodes.size(), 2U);
  const NodeDescription& n = d.nodes[0];
  EXPECT_EQ(n.exec, "vtt_planner");
  EXPECT_EQ(n.name, "planner");
  EXPECT_EQ(n.ros_namespace, "/robot");
  EXPECT_EQ(n.args, (std::vector<std::string>{"--scenario", "/share/vtt/config/s 1.yaml", "-v"}));
  EXPECT_EQ(n.param_files, (std::vector<std::string>{"/share/vtt/config/planner.yaml"}));
  ASSERT_EQ(n.params.size(), 4U);
  EXPECT_EQ(n.params[0].name, "rate");
  EXPECT_EQ(n.params[0].value, "10");
  EXPECT_EQ(n.params[1].value, "'map'");  // quoted in YAML: stays a string for ROS 2
  EXPECT_EQ(n.params[2].value, "[1.0, 2.5]");
  EXPECT_EQ(n.params[3].name, "limits.v_max");
  ASSERT_EQ(n.remaps.size(), 1U);
  EXPECT_EQ(n.remaps[0].to, "/vtt/tube");
  ASSERT_EQ(n.env.size(), 1U);
  EXPECT_TRUE(n.respawn);
  EXPECT_DOUBLE_EQ(n.respawn_delay_s, 0.5);
  EXPECT_EQ(n.respawn_max_retries, 3);
  EXPECT_EQ(n.output, OutputMode::kLog);
  EXPECT_EQ(n.dds, "cyclonedds");  // the command line overrides the default
  EXPECT_EQ(n.where.line, 6);
  EXPECT_TRUE(d.nodes[1].on_exit_shutdown);
  ASSERT_EQ(d.env.size(), 1U);
  EXPECT_EQ(d.args.at("rate"), "10");
}

struct BadCase {
  const char* text;
  const char* location;  // "file:line:column" prefix expected
  const char* what;      // a part of the message
};

class LaunchParserErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(LaunchParserErrors, SayFileLineAndWhat) {
  const BadCase& c = GetParam();
  const std::string msg = error_of(c.text);
  EXPECT_EQ(msg.rfind(std::string("/b/test.launch.yaml:") + c.location, 0), 0U) << msg;
  EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LaunchParserErrors,
    ::testing::Values(
        BadCase{"launch:\n  - node: {exec: a, exce: b}\n", "2:21:", "unknown key 'exce'"},
        BadCase{"launch:\n  - node: {name: a}\n", "2:11:", "missing required key 'exec'"},
        BadCase{"launch:\n  - nod: {exec: a}\n", "2:5:", "unknown launch entry 'nod'"},
        BadCase{"launch:\n  - node: {exec: a, respawn: maybe}\n", "2:30:", "true or false"},
        BadCase{"launch:\n  - node: {exec: a, respawn_delay: -1}\n", "2:36:", ">= 0"},
        BadCase{"launch:\n  - node: {exec: a, output: loud}\n", "2:29:", "screen, log or both"},
        BadCase{"launch:\n  - node: {exec: a, dds: opendds}\n", "2:26:", "fastdds or cyclonedds"},
        BadCase{"launch:\n  - node: {exec: a, on_exit: restart}\n", "2:30:", "only 'shutdown'"},
        BadCase{"launch:\n  - node: {exec: a, name: 9x}\n", "2:27:", "invalid node name"},
        BadCase{"launch:\n  - node: {exec: a, args: \"'open\"}\n", "2:27:", "unterminated"},
        BadCase{"launch:\n  - node: {exec: $(var x)}\n", "2:18:", "$(var x)"},
        BadCase{"launch:\n  - node: {exec: a, param: [{name: p}]}\n", "2:29:", "needs 'value'"},
        BadCase{"launch:\n  - node: {exec: a, remap: [{from: x}]}\n", "2:29:", "'to'"},
        BadCase{"launch:\n  - arg: {name: x}\n", "2:10:", "has no default"},
        BadCase{"launch:\n  - node: {exec: a, name: n}\n  - node: {exec: b, name: n}\n",
                "3:11:", "already used at /b/test.launch.yaml:2"},
        BadCase{"launch:\n  - node: {exec: a, respawn: true, on_exit: shutdown}\n",
                "2:45:", "cannot both respawn"},
        BadCase{"launch:\n  - node: {exec: a\n", "3:1:", "malformed YAML"},
        BadCase{"nodes: []\n", "1:1:", "unknown key 'nodes'"},
        BadCase{"launch: {node: {}}\n", "1:9:", "must be a list"}));

TEST(LaunchParser, UndeclaredCommandLineArgumentIsAnError) {
  const std::string msg = error_of("launch:\n  - arg: {name: a, default: x}\n", {{"b", "1"}});
  EXPECT_NE(msg.find("'b:=1'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("declared: a"), std::string::npos) << msg;
}

TEST(LaunchParser, EmptyFileIsAnError) { EXPECT_NE(error_of("").find("empty"), std::string::npos); }

TEST(ShellWords, QuotesAndEscapes) {
  EXPECT_EQ(split_shell_words(R"(a 'b c' "d \"e\"" f\ g)"),
            (std::vector<std::string>{"a", "b c", "d \"e\"", "f g"}));
  EXPECT_TRUE(split_shell_words("   ").empty());
  EXPECT_EQ(split_shell_words("''"), (std::vector<std::string>{""}));
}

}  // namespace
}  // namespace vtt::launch
