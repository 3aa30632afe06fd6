#include "scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../core/planning/reference_scenario.hpp"
#include "config/config_error.hpp"
#include "config/yaml_loader.hpp"

namespace vtt::scenario {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(VTT_SOURCE_DIR) / "config/scenarios";

bool same(const StateBox& a, const StateBox& b) { return a == b; }

TEST(ScenarioLoader, ReferenceFileIsTheIssueScenario) {
  const Scenario s = load_scenario(kScenarios / "reference.yaml");
  const Scenario ref = test::reference_scenario();
  EXPECT_EQ(s.name, "reference");
  EXPECT_TRUE(s.workspace == ref.workspace);
  ASSERT_EQ(s.obstacles.size(), 2U);
  EXPECT_TRUE(s.obstacles[0] == ref.obstacles[0]);
  EXPECT_TRUE(s.obstacles[1] == ref.obstacles[1]);
  EXPECT_TRUE(same(s.initial, ref.initial));
  EXPECT_TRUE(same(s.goal, ref.goal));
  EXPECT_TRUE(s.goal(2).is_entire());
  EXPECT_EQ(s.controls.v_min, 0.2);
  EXPECT_EQ(s.controls.u_max, 1.0);
  EXPECT_EQ(s.disturbance.dv, 0.02);
  EXPECT_EQ(s.disturbance.du, 0.02);
  EXPECT_EQ(s.sensor.theta, 0.01);
  EXPECT_EQ(s.tracking_margin.x, ref.tracking_margin.x);
  EXPECT_EQ(s.tracking_margin.theta, ref.tracking_margin.theta);
  EXPECT_EQ(s.planner.max_iterations, ref.planner.max_iterations);
  EXPECT_EQ(s.planner.steps_per_edge, 4);
  EXPECT_TRUE(std::isinf(s.planner.max_time_s));
}

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  for (const char* name : {"reference", "narrow_passage", "unsolvable", "start_in_collision"}) {
    EXPECT_NO_THROW(load_scenario(kScenarios / (std::string(name) + ".yaml"))) << name;
  }
}

// Replaces `from` by `to` in the reference text and returns the ConfigError's message.
std::string error_for(const std::string& from, const std::string& to) {
  std::ifstream in(kScenarios / "reference.yaml");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    scenario_from(config::parse_yaml_text(text, "bad.yaml"));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScenarioLoader, BadFilesSayWhereAndWhat) {
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"obstacles:", "obstacle:", "bad.yaml:5:1"},  // typo: unknown key
      {"{x: [2.5, 3.5], y: [0, 6]}", "{x: [3.5, 2.5], y: [0, 6]}", "obstacles[0].x"},
      {"{x: [2.5, 3.5], y: [0, 6]}", "{x: [2.5, 2.5], y: [0, 6]}", "lower < upper"},
      {"v: [0.2, 1.0]", "v: [0, 1.0]", "controls.v"},
      {"tracking_margin: {x: 0.25", "tracking_margin: {x: 0.01", "exceed the sensor"},
      {"mode: tracking_margin", "mode: closed_loop", "planner.mode"},
      {"theta: [1.5207963267948965, 1.6207963267948966]", "theta: any", "initial.theta"},
      {"goal_bias: 0.1", "goal_bias: 1.5", "planner.goal_bias"},
      {"steps_per_edge: 4 ", "steps_per_edge: 0 ", "planner.steps_per_edge"},
      {"seed: 1", "seed: 1\n  speeds: [2.0]", "planner.speeds[0]"},
      {"edge_duration_s: 1.0", "edge_duration_s: 20.0", "use more steps per edge"},
      {"speed_relative: 0.02", "speed_relative: abc", "disturbance.speed_relative"},
      // An error in a box's second value (a Debug build aborted in Eigen's comma initializer).
      {"workspace: {x: [0, 10], y: [0, 10]}", "workspace: {x: [0, 10], y: [10, 0]}", "workspace.y"},
      {"initial: {x: [0.9, 1.1], y: [0.9, 1.1]", "initial: {x: [0.9, 1.1], y: [1.1, 0.9]",
       "initial.y"},
      // Start and goal placements no plan can satisfy, at the box's own line.
      {"initial: {x: [0.9, 1.1]", "initial: {x: [2.9, 3.1]", "initial: the start box"},
      {"initial: {x: [0.9, 1.1]", "initial: {x: [2.9, 3.1]", "inside obstacles[0]"},
      {"goal: {x: [8, 9.5]", "goal: {x: [18, 19.5]", "has no point in the workspace"},
      {"goal: {x: [8, 9.5], y: [0.5, 2.5]", "goal: {x: [2.6, 3.4], y: [0.5, 2.5]",
       "goal: the goal box"},
  };
  for (const Case& c : cases) {
    const std::string message = error_for(c.from, c.to);
    EXPECT_NE(message.find(c.expect), std::string::npos) << c.to << " -> " << message;
    EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
    if (std::getenv("VTT_SHOW_ERRORS") != nullptr) std::printf("%s\n", message.c_str());
  }
}

TEST(ScenarioLoader, MissingFileIsAConfigError) {
  EXPECT_THROW(load_scenario(kScenarios / "no_such.yaml"), config::ConfigError);
}

}  // namespace
}  // namespace vtt::scenario
