#include "config/config_node.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "config/yaml_loader.hpp"
#include "error_matchers.hpp"
#include "temp_dir.hpp"

namespace vtt::config {
namespace {

using testing::expect_config_error;
using testing::TempDir;

constexpr const char* kScenario =
    "robot:\n"           // 1
    "  speed: 1.5\n"     // 2
    "  count: 3\n"       // 3
    "obstacles:\n"       // 4
    "  - x: [0, 1]\n"    // 5
    "    y: [0.5, 2]\n"  // 6
    "  - x: abc\n"       // 7
    "    y: [2, 3]\n";   // 8

class ConfigNodeTest : public ::testing::Test {
 protected:
  ConfigNode load(const std::string& text) {
    file_ = dir_.write("scenario.yaml", text).string();
    return load_yaml_file(file_);
  }

  TempDir dir_;
  std::string file_;
};

TEST_F(ConfigNodeTest, ReadsTypedValues) {
  const ConfigNode root = load(kScenario);
  const ConfigNode robot = root.at("robot");
  EXPECT_EQ(robot.required<double>("speed"), 1.5);
  EXPECT_EQ(robot.required<double>("count"), 3.0);  // integers are accepted as reals
  EXPECT_EQ(robot.required<int>("count"), 3);
  EXPECT_EQ(robot.optional<int>("missing", 7), 7);
  EXPECT_EQ(root.at("obstacles").at(std::size_t{0}).required<Bounds>("y"), (Bounds{0.5, 2.0}));
  EXPECT_EQ(root.at("obstacles").size(), 2U);
  EXPECT_TRUE(root.has("robot"));
  EXPECT_FALSE(root.has("goal"));
}

TEST_F(ConfigNodeTest, WrongTypeGivesFileLineColumnAndKeyPath) {
  const ConfigNode root = load(kScenario);
  const ConfigNode second = root.at("obstacles").elements().at(1);
  const ConfigError error =
      expect_config_error([&] { (void)second.required<Bounds>("x"); }, file_, 7, 8,
                          "obstacles[1].x", "expected a sequence of 2 numbers [lower, upper]");
  EXPECT_EQ(std::string(error.what()),
            file_ +
                ":7:8: obstacles[1].x: expected a sequence of 2 numbers [lower, upper], got "
                "\"abc\"");
}

TEST_F(ConfigNodeTest, MalformedYamlReportsTheParserPosition) {
  // An unterminated flow sequence; yaml-cpp stops at line 2, column 2.
  expect_config_error([&] { (void)load("a: [1, 2\nb: 3\n"); }, file_, 2, 2, "", "malformed YAML");
  // A tab used for indentation.
  expect_config_error([&] { (void)load("a:\n\tb: 1\n"); }, file_, 2, 3, "", "malformed YAML");
}

TEST_F(ConfigNodeTest, MissingFileAndDirectoryAreClear) {
  const std::string missing = (dir_.path() / "nope.yaml").string();
  expect_config_error([&] { (void)load_yaml_file(missing); }, missing, 0, 0, "", "no such file");
  const std::string folder = dir_.path().string();
  expect_config_error([&] { (void)load_yaml_file(folder); }, folder, 0, 0, "",
                      "not a regular file");
}

TEST_F(ConfigNodeTest, MissingKeyIsReportedAtItsMapping) {
  const ConfigNode root = load(kScenario);
  expect_config_error([&] { (void)root.at("robot").required<double>("wheelbase"); }, file_, 2, 3,
                      "robot", "missing required key \"wheelbase\"");
  expect_config_error([&] { (void)root.at("goal"); }, file_, 1, 1, "",
                      "missing required key \"goal\"");
}

TEST_F(ConfigNodeTest, NullValueIsReportedAtItsKey) {
  const ConfigNode root = load("speed:\nother: 1\n");
  expect_config_error([&] { (void)root.required<double>("speed"); }, file_, 1, 1, "speed",
                      "expected a number, got nothing (null)");
  EXPECT_EQ(root.optional<double>("speed", 2.0), 2.0);  // null reads as absent for optional
}

TEST_F(ConfigNodeTest, QuotedNumbersAreStringsNotNumbers) {
  const ConfigNode root = load("speed: \"1.0\"\nname: 123\nflag: 'true'\n");
  expect_config_error([&] { (void)root.required<double>("speed"); }, file_, 1, 8, "speed",
                      "expected a number, got the quoted string \"1.0\"");
  expect_config_error([&] { (void)root.required<bool>("flag"); }, file_, 3, 7, "flag",
                      "expected a boolean (true or false), got the quoted string \"true\"");
  EXPECT_EQ(root.required<std::string>("name"), "123");  // any scalar is text
}

TEST_F(ConfigNodeTest, IntegersAreCheckedAgainstTheirType) {
  const ConfigNode root =
      load("real: 2.5\nbig: 3000000000\nnegative: -1\nhuge: 99999999999999999999\n");
  expect_config_error([&] { (void)root.required<int>("real"); }, file_, 1, 7, "real",
                      "expected an integer, got 2.5");
  expect_config_error([&] { (void)root.required<int>("big"); }, file_, 2, 6, "big",
                      "expected a value in [-2147483648, 2147483647], got 3000000000");
  expect_config_error([&] { (void)root.required<unsigned>("negative"); }, file_, 3, 11, "negative",
                      "expected a value in [0, 4294967295], got -1");
  expect_config_error([&] { (void)root.required<long>("huge"); }, file_, 4, 7, "huge",
                      "out of the 64-bit range");
  EXPECT_EQ(root.required<long>("big"), 3000000000L);
}

TEST_F(ConfigNodeTest, UnknownKeyIsReportedAtTheKeyWithASuggestion) {
  const ConfigNode root = load("robot:\n  speed: 1\n  wheelbas: 2\n");
  const ConfigError error = expect_config_error(
      [&] {
        root.at("robot").expect_only({"speed", "wheelbase"});
      },
      file_, 3, 3, "robot.wheelbas", "unknown key \"wheelbas\"");
  EXPECT_NE(error.problem().find("did you mean \"wheelbase\"?"), std::string::npos);
  EXPECT_NE(error.problem().find("allowed keys: speed, wheelbase"), std::string::npos);
  EXPECT_NO_THROW(root.expect_only({"robot"}));
}

TEST_F(ConfigNodeTest, InvertedIntervalIsReportedAtTheInterval) {
  const ConfigNode root = load("box:\n  x: [2, 1]\n  y: [1]\n");
  expect_config_error([&] { (void)root.at("box").required<Bounds>("x"); }, file_, 2, 6, "box.x",
                      "inverted interval: lower bound 2 is greater than upper bound 1");
  expect_config_error([&] { (void)root.at("box").required<Bounds>("y"); }, file_, 3, 6, "box.y",
                      "got a sequence of 1 element");
}

TEST_F(ConfigNodeTest, NonFiniteNumbersNeedPermission) {
  const ConfigNode root = load("limit: .inf\nvalue: .nan\nrange: [-.inf, 5]\nbig: 1e400\n");
  expect_config_error([&] { (void)root.required<double>("limit"); }, file_, 1, 8, "limit",
                      "expected a finite number, got .inf");
  EXPECT_EQ(root.at("limit").as_double(Infinity::kAllow), std::numeric_limits<double>::infinity());
  expect_config_error([&] { (void)root.at("value").as_double(Infinity::kAllow); }, file_, 2, 8,
                      "value", "NaN is never allowed");
  expect_config_error([&] { (void)root.required<Bounds>("range"); }, file_, 3, 9, "range[0]",
                      "expected a finite number, got -.inf");
  EXPECT_EQ(root.at("range").as_bounds(Infinity::kAllow).lower,
            -std::numeric_limits<double>::infinity());
  expect_config_error([&] { (void)root.required<double>("big"); }, file_, 4, 6, "big",
                      "out of the range of a double");
}

TEST_F(ConfigNodeTest, DuplicateKeysAreRejected) {
  expect_config_error([&] { (void)load("a: 1\nb:\n  c: 1\n  c: 2\n"); }, file_, 4, 3, "b.c",
                      "duplicate key \"c\" (first defined at line 3)");
}

TEST_F(ConfigNodeTest, SequencesAndRangeChecks) {
  const ConfigNode root = load("v: [1, 2.5, -3]\nw: [1, x]\nzero: 0\nratio: 1.5\n");
  EXPECT_EQ(root.required<std::vector<double>>("v"), (std::vector<double>{1.0, 2.5, -3.0}));
  expect_config_error([&] { (void)root.required<std::vector<double>>("w"); }, file_, 2, 8, "w[1]",
                      "expected a number, got \"x\"");
  expect_config_error([&] { (void)root.required_positive("zero"); }, file_, 3, 7, "zero",
                      "expected a positive number (> 0), got 0");
  EXPECT_EQ(root.required_non_negative("zero"), 0.0);
  expect_config_error([&] { (void)root.required_in_range("ratio", 0.0, 1.0); }, file_, 4, 8,
                      "ratio", "expected a value in [0, 1], got 1.5");
  expect_config_error([&] { (void)root.required<std::vector<double>>("ratio"); }, file_, 4, 8,
                      "ratio", "expected a sequence, got 1.5");
}

TEST_F(ConfigNodeTest, WrongShapesSayWhatWasFound) {
  const ConfigNode root = load("robot: fast\nlist: [1, 2]\n");
  expect_config_error([&] { (void)root.at("robot").required<double>("speed"); }, file_, 1, 8,
                      "robot", "expected a mapping with key \"speed\", got \"fast\"");
  expect_config_error([&] { (void)root.required<std::string>("list"); }, file_, 2, 7, "list",
                      "expected a string, got a sequence of 2 elements");
  expect_config_error([&] { (void)root.at("list").at(std::size_t{5}); }, file_, 2, 7, "list",
                      "expected at least 6 elements");
}

TEST_F(ConfigNodeTest, CustomChecksFailAtTheNode) {
  const ConfigNode root = load(kScenario);
  const ConfigNode start = root.at("obstacles").at(std::size_t{0});
  expect_config_error([&] { start.fail("the start box is inside this obstacle"); }, file_, 5, 5,
                      "obstacles[0]", "the start box is inside this obstacle");
}

TEST_F(ConfigNodeTest, EmptyDocumentReadsAsEmptyMapping) {
  const ConfigNode root = load("");
  EXPECT_TRUE(root.is_null());
  EXPECT_TRUE(root.entries().empty());
  EXPECT_NO_THROW(root.expect_only({}));
  EXPECT_EQ(root.optional<int>("anything", 4), 4);
  try {
    (void)root.at("robot");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.file(), file_);
    EXPECT_NE(error.problem().find("\"robot\""), std::string::npos);
  }
}

TEST(ConfigNodeText, BooleansAndEntriesInFileOrder) {
  const ConfigNode root = parse_yaml_text("b: yes\na: off\nc: maybe\n", "<text>");
  EXPECT_TRUE(root.required<bool>("b"));
  EXPECT_FALSE(root.required<bool>("a"));
  expect_config_error([&] { (void)root.required<bool>("c"); }, "<text>", 3, 4, "c",
                      "expected a boolean (true or false), got \"maybe\"");
  std::vector<std::string> keys;
  for (const auto& [key, value] : root.entries()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"b", "a", "c"}));
}

TEST(ConfigNodeText, AliasBombIsRefused) {
  // Each level doubles the node count through aliases: 2^30 nodes if fully visited.
  std::string text = "a0: &a0 [x, x]\n";
  for (int i = 1; i <= 30; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) +
            ", *a" + std::to_string(i - 1) + "]\n";
  }
  expect_config_error([&] { (void)parse_yaml_text(text, "<bomb>"); }, "<bomb>", 0, 0, "",
                      "document too large");
}

}  // namespace
}  // namespace vtt::config
