#include "config/parameter_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "error_matchers.hpp"
#include "temp_dir.hpp"

namespace vtt::config {
namespace {

using testing::expect_config_error;
using testing::TempDir;

constexpr const char* kParameters =
    "/**:\n"                       // 1
    "  ros__parameters:\n"         // 2
    "    use_sim_time: false\n"    // 3
    "    rate_hz: 50\n"            // 4
    "    qos_file: shared.yaml\n"  // 5
    "/robot1/planner:\n"           // 6
    "  ros__parameters:\n"         // 7
    "    rate_hz: 20\n"            // 8
    "    sampling:\n"              // 9
    "      seed: 7\n"              // 10
    "      goal_bias: 0.05\n"      // 11
    "    names: [a, b]\n"          // 12
    "    gains: [1, 2.5]\n"        // 13
    "    flags: [true, false]\n"   // 14
    "    ids: [1, 2, 3]\n"         // 15
    "    label: \"42\"\n"          // 16
    "/**/planner:\n"               // 17
    "  ros__parameters:\n"         // 18
    "    rate_hz: 30\n"            // 19
    "    mode: wildcard\n"         // 20
    "/robot1/*:\n"                 // 21
    "  ros__parameters:\n"         // 22
    "    robot_frame: robot1\n"    // 23
    "tracker:\n"                   // 24
    "  ros__parameters:\n"         // 25
    "    gain: 2.0\n"              // 26
    "robot2:\n"                    // 27
    "  planner:\n"                 // 28
    "    ros__parameters:\n"       // 29
    "      rate_hz: 10\n";         // 30

class ParameterFileTest : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    return dir_.write(name, text).string();
  }
  ParameterSet load_for(const std::string& node, const std::vector<std::string>& files) {
    return load_node_parameters(std::vector<std::filesystem::path>(files.begin(), files.end()),
                                node);
  }

  TempDir dir_;
};

TEST(NodePattern, MatchesLikeRos2) {
  EXPECT_TRUE(node_pattern_matches("/**", "/planner"));
  EXPECT_TRUE(node_pattern_matches("/**", "/a/b/planner"));
  EXPECT_TRUE(node_pattern_matches("/*", "/planner"));
  EXPECT_FALSE(node_pattern_matches("/*", "/robot1/planner"));
  EXPECT_TRUE(node_pattern_matches("/**/planner", "/planner"));
  EXPECT_TRUE(node_pattern_matches("/**/planner", "/a/b/planner"));
  EXPECT_FALSE(node_pattern_matches("/**/planner", "/a/b/tracker"));
  EXPECT_TRUE(node_pattern_matches("/robot1/*", "/robot1/planner"));
  EXPECT_FALSE(node_pattern_matches("/robot1/*", "/robot1/sub/planner"));
  EXPECT_FALSE(node_pattern_matches("/robot1/*", "/robot2/planner"));
  EXPECT_TRUE(node_pattern_matches("/*/planner", "/robot1/planner"));
  EXPECT_FALSE(node_pattern_matches("/*/planner", "/planner"));
  EXPECT_TRUE(node_pattern_matches("/robot1/planner", "/robot1/planner"));
  EXPECT_FALSE(node_pattern_matches("/planner", "/robot1/planner"));
  EXPECT_FALSE(node_pattern_matches("/plan*", "/planner"));  // no partial-token wildcards
  EXPECT_TRUE(node_pattern_matches("/**/**/**/**/**/**/**/**/**/**/**/**/x", "/a/b/c/d/e/f/x"));
}

TEST_F(ParameterFileTest, ReadsBlocksWithFullyQualifiedPatterns) {
  const auto blocks = read_parameter_file(write("params.yaml", kParameters));
  std::vector<std::string> patterns;
  patterns.reserve(blocks.size());
  for (const auto& block : blocks) patterns.push_back(block.node_pattern);
  EXPECT_EQ(patterns, (std::vector<std::string>{"/**", "/robot1/planner", "/**/planner",
                                                "/robot1/*", "/tracker", "/robot2/planner"}));
  EXPECT_EQ(blocks[1].parameters.size(), 8U);
  EXPECT_EQ(blocks[1].parameters[1].name, "sampling.seed");
}

TEST_F(ParameterFileTest, ExactNodeNameOverridesWildcardsWhereverTheyAre) {
  const std::string file = write("params.yaml", kParameters);
  const ParameterSet p = load_for("/robot1/planner", {file});
  EXPECT_EQ(p.required<int>("rate_hz"), 20);  // line 8 beats the later /**/planner (line 19)
  EXPECT_EQ(p.find("rate_hz")->where.line, 8);
  EXPECT_EQ(p.required<std::string>("mode"), "wildcard");
  EXPECT_EQ(p.required<std::string>("robot_frame"), "robot1");
  EXPECT_EQ(p.required<std::string>("qos_file"), "shared.yaml");
  EXPECT_FALSE(p.required<bool>("use_sim_time"));
  EXPECT_EQ(p.required<std::int64_t>("sampling.seed"), 7);
  EXPECT_EQ(p.required<double>("sampling.goal_bias"), 0.05);
  EXPECT_EQ(p.required<std::vector<std::string>>("names"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(p.required<std::vector<double>>("gains"), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(p.required<std::vector<bool>>("flags"), (std::vector<bool>{true, false}));
  EXPECT_EQ(p.required<std::vector<std::int64_t>>("ids"), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(p.required<std::vector<double>>("ids"), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(p.required<std::string>("label"), "42");  // quoted: a string
  EXPECT_EQ(p.required<double>("rate_hz"), 20.0);     // an integer reads as a double
  EXPECT_EQ(p.required<Bounds>("gains"), (Bounds{1.0, 2.5}));
  const Parameter* seed = p.find("sampling.seed");
  ASSERT_NE(seed, nullptr);
  EXPECT_EQ(seed->where.file, file);
  EXPECT_EQ(seed->where.line, 10);
  EXPECT_EQ(seed->where.column, 13);
}

TEST_F(ParameterFileTest, LaterWildcardOverridesEarlierWildcard) {
  const std::string file = write("params.yaml", kParameters);
  const ParameterSet root = load_for("/planner", {file});
  EXPECT_EQ(root.required<int>("rate_hz"), 30);  // /**/planner (line 19) after /** (line 4)
  EXPECT_FALSE(root.has("robot_frame"));
  EXPECT_FALSE(root.has("sampling.seed"));
  const ParameterSet deep = load_for("/robot1/sub/planner", {file});
  EXPECT_EQ(deep.required<int>("rate_hz"), 30);
  EXPECT_FALSE(deep.has("robot_frame"));  // /robot1/* is one token only
  EXPECT_EQ(load_for("/robot2/planner", {file}).required<int>("rate_hz"), 10);
  const ParameterSet tracker = load_for("/tracker", {file});
  EXPECT_EQ(tracker.required<double>("gain"), 2.0);
  EXPECT_EQ(tracker.required<int>("rate_hz"), 50);
  EXPECT_FALSE(tracker.has("mode"));
}

TEST_F(ParameterFileTest, LaterFilesOverrideEarlierOnesOfTheSameKind) {
  const std::string base = write("base.yaml",
                                 "planner:\n  ros__parameters:\n    a: 1\n    b: 1\n"
                                 "/**:\n  ros__parameters:\n    c: 1\n");
  const std::string site = write("site.yaml",
                                 "/planner:\n  ros__parameters:\n    a: 2\n"
                                 "/**:\n  ros__parameters:\n    b: 2\n    c: 2\n");
  const ParameterSet p = load_for("/planner", {base, site});
  EXPECT_EQ(p.required<int>("a"), 2);  // exact, later file
  EXPECT_EQ(p.required<int>("b"), 1);  // exact in the earlier file beats wildcard in the later
  EXPECT_EQ(p.required<int>("c"), 2);  // wildcard, later file
  EXPECT_EQ(p.find("a")->where.file, site);
  EXPECT_EQ(p.find("b")->where.file, base);
  EXPECT_EQ(p.origin(), base + ", " + site);
}

TEST_F(ParameterFileTest, TypeErrorsPointAtTheLineThatSetTheValue) {
  const std::string file = write("params.yaml", kParameters);
  const ParameterSet p = load_for("/robot1/planner", {file});
  const ConfigError error =
      expect_config_error([&] { (void)p.required<int>("sampling.goal_bias"); }, file, 11, 18,
                          "sampling.goal_bias", "expected an integer, got double 0.05");
  EXPECT_EQ(std::string(error.what()),
            file + ":11:18: sampling.goal_bias: expected an integer, got double 0.05");
  expect_config_error([&] { (void)p.required<double>("label"); }, file, 16, 12, "label",
                      "expected a number, got string \"42\"");
  expect_config_error([&] { (void)p.required<std::vector<bool>>("ids"); }, file, 15, 10, "ids",
                      "expected a boolean array, got integer array [1, 2, 3]");
  expect_config_error([&] { (void)p.required<Bounds>("ids"); }, file, 15, 10, "ids",
                      "expected an array of 2 numbers [lower, upper]");
  EXPECT_EQ(p.required<std::uint8_t>("sampling.seed"), 7);
}

TEST_F(ParameterFileTest, RangeAndMissingAndUnknownParameters) {
  const std::string file =
      write("planner.yaml",
            "/**:\n  ros__parameters:\n    shared_knob: 1\n"
            "planner:\n  ros__parameters:\n    period: 0\n    window: [3, 1]\n"
            "    limit: .inf\n    tries: 300\n    use_sim_time: true\n    perod: 1\n");
  const ParameterSet p = load_for("/planner", {file});
  expect_config_error([&] { (void)p.required_positive("period"); }, file, 6, 13, "period",
                      "expected a positive number (> 0), got 0");
  expect_config_error([&] { (void)p.required<Bounds>("window"); }, file, 7, 13, "window",
                      "inverted interval: lower bound 3 is greater than upper bound 1");
  expect_config_error([&] { (void)p.required<double>("limit"); }, file, 8, 12, "limit",
                      "expected a finite number, got .inf");
  expect_config_error([&] { (void)p.required<std::uint8_t>("tries"); }, file, 9, 12, "tries",
                      "expected a value in [0, 255], got 300");
  expect_config_error([&] { (void)p.required_in_range<int>("tries", 1, 100); }, file, 9, 12,
                      "tries", "expected a value in [1, 100], got 300");
  // A missing parameter is reported in the node's own block (where it would be added).
  expect_config_error([&] { (void)p.required<int>("horizon"); }, file, 6, 5, "horizon",
                      "missing required parameter of node /planner in its block");
  EXPECT_EQ(p.optional<int>("horizon", 5), 5);
  // shared_knob comes from a wildcard block and use_sim_time is universal: neither is unknown.
  const ConfigError error = expect_config_error(
      [&] {
        p.expect_only({"period", "window", "limit", "tries"});
      },
      file, 11, 12, "perod",
      "unknown parameter \"perod\" for node /planner (did you mean \"period\"?)");
  EXPECT_NO_THROW(p.expect_only({"period", "window", "limit", "tries", "perod"}));
  (void)error;
}

// The shipped files use `/**/planner:` so namespaced nodes get them: a block that names the node
// keeps typos errors, unlike `/**` and `/ns/*`, which can reach nodes of other names.
TEST_F(ParameterFileTest, NodeNamedWildcardBlocksKeepTyposErrors) {
  const std::string file = write("planner.yaml",
                                 "/**:\n  ros__parameters:\n    for_all: 1\n"
                                 "/robot1/*:\n  ros__parameters:\n    for_robot1: 1\n"
                                 "/**/planner:\n  ros__parameters:\n    period: 1\n    perod: 1\n");
  const ParameterSet p = load_for("/robot1/planner", {file});
  expect_config_error([&] { p.expect_only({"period"}); }, file, 10, 12, "perod",
                      "unknown parameter \"perod\" for node /robot1/planner");
  EXPECT_NO_THROW(p.expect_only({"period", "perod"}));
  EXPECT_TRUE(reaches_other_node_names("/**"));
  EXPECT_TRUE(reaches_other_node_names("/robot1/*"));
  EXPECT_FALSE(reaches_other_node_names("/**/planner"));
  EXPECT_FALSE(reaches_other_node_names("/*/planner"));
  EXPECT_FALSE(reaches_other_node_names("/planner"));
}

TEST_F(ParameterFileTest, MalformedFilesAreReportedWithFileAndLine) {
  const auto expect_file_error = [&](const std::string& text, int line, int column,
                                     const std::string& key, const std::string& problem) {
    const std::string file = write("bad.yaml", text);
    expect_config_error([&] { (void)read_parameter_file(file); }, file, line, column, key, problem);
  };
  expect_file_error("planner:\n  ros__parameters:\n    a: [1, 2\n", 4, 1, "", "malformed YAML");
  expect_file_error("planner:\n  max: 3\n", 2, 8, "planner.max",
                    "\"max\" of node \"/planner\" is not under \"ros__parameters:\"");
  expect_file_error("planner: 3\n", 1, 10, "planner",
                    "expected \"ros__parameters:\" under node name \"/planner\", got 3");
  expect_file_error("ros__parameters:\n  a: 1\n", 2, 3, "ros__parameters",
                    "ros__parameters must be under a node name");
  expect_file_error("- planner\n", 1, 1, "", "expected a mapping of node names");
  expect_file_error("p:\n  ros__parameters: [1]\n", 2, 20, "p.ros__parameters",
                    "expected a mapping of parameter names to values");
  expect_file_error("p:\n  ros__parameters:\n    a: []\n", 3, 8, "p.ros__parameters.a",
                    "empty sequence");
  expect_file_error("p:\n  ros__parameters:\n    a: [1, x]\n", 3, 12, "p.ros__parameters.a[1]",
                    "element 0 is integer, this one is string");
  expect_file_error("p:\n  ros__parameters:\n    a: [[1]]\n", 3, 9, "p.ros__parameters.a[0]",
                    "expected a scalar array element");
  expect_file_error("p:\n  ros__parameters:\n    a:\n    b: 1\n", 3, 5, "p.ros__parameters.a",
                    "parameter has no value");
  expect_file_error("p:\n  ros__parameters:\n    a: 1\n    a: 2\n", 4, 5, "p.ros__parameters.a",
                    "duplicate key");
  expect_file_error("p:\n  ros__parameters:\n    a: 99999999999999999999\n", 3, 8,
                    "p.ros__parameters.a", "out of the 64-bit range");
}

TEST_F(ParameterFileTest, MixedIntegerAndDoubleArrayIsADoubleArray) {
  const std::string file = write("p.yaml", "p:\n  ros__parameters:\n    a: [0, 1.5, -.inf]\n");
  const auto blocks = read_parameter_file(file);
  ASSERT_EQ(blocks.size(), 1U);
  const auto* values = std::get_if<std::vector<double>>(&blocks[0].parameters[0].value);
  ASSERT_NE(values, nullptr);
  EXPECT_EQ((*values)[1], 1.5);
  EXPECT_TRUE(std::isinf((*values)[2]));
}

}  // namespace
}  // namespace vtt::config
