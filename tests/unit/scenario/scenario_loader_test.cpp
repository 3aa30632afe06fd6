#include "scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

#include "../core/planning/reference_scenario.hpp"
#include "config/config_error.hpp"
#include "config/yaml_loader.hpp"
#include "core/map/grid_boxes.hpp"
#include "decimal_oracle.hpp"
#include "map_io/map_file.hpp"

namespace vtt::scenario {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(VTT_SOURCE_DIR) / "config/scenarios";

bool same(const StateBox& a, const StateBox& b) { return a == b; }

// Within one ulp of `near` on the side of `outer`, or equal (the decimal was exact).
bool one_ulp_out(double value, double near, double outer) {
  return value == near || value == std::nextafter(near, outer);
}

TEST(ScenarioLoader, ReferenceFileIsTheIssueScenario) {
  const Scenario s = load_scenario(kScenarios / "reference.yaml");
  const Scenario ref = test::reference_scenario();
  EXPECT_EQ(s.name, "reference");
  // Exact decimals (0, 10, 2.5, 8, 9.5, 1.0, ...) load exactly.
  EXPECT_TRUE(s.workspace == ref.workspace);
  ASSERT_EQ(s.obstacles.size(), 2U);
  EXPECT_TRUE(s.obstacles[0] == ref.obstacles[0]);
  EXPECT_TRUE(s.obstacles[1] == ref.obstacles[1]);
  EXPECT_TRUE(same(s.goal, ref.goal));
  EXPECT_TRUE(s.goal(2).is_entire());
  // 0.9, 1.1 and the headings are not doubles: the start box is the nearest one grown by at most
  // an ulp per side.
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(one_ulp_out(s.initial(i).lower(), ref.initial(i).lower(), -1e300)) << i;
    EXPECT_TRUE(one_ulp_out(s.initial(i).upper(), ref.initial(i).upper(), 1e300)) << i;
  }
  EXPECT_EQ(s.controls.v_min, 0.2);  // the nearest double to 0.2 is above it: already inward
  EXPECT_EQ(s.controls.u_max, 1.0);
  EXPECT_EQ(s.disturbance.dv, 0.02);  // nearest to 0.02 and 0.01 are above: already outward
  EXPECT_EQ(s.disturbance.du, 0.02);
  EXPECT_EQ(s.sensor.theta, 0.01);
  EXPECT_EQ(s.tracking_margin.x, ref.tracking_margin.x);
  EXPECT_EQ(s.tracking_margin.theta, std::nextafter(0.15, 1.0));  // nearest 0.15 is below it
  EXPECT_EQ(s.planner.max_iterations, ref.planner.max_iterations);
  EXPECT_EQ(s.planner.steps_per_edge, 4);
  EXPECT_TRUE(std::isinf(s.planner.max_time_s));
}

// Every number of this scenario is a decimal that no double equals; each must load to the double
// on the safe side of the decimal written, and to the closest such double.
constexpr const char* kInexact = R"(name: decimals
workspace: {x: [0.1, 9.7], y: [0.3, 9.9]}
obstacles:
  - {x: [2.1, 3.3], y: [0.1, 6.7]}
  - {x: [5.3, 6.1], y: [3.9, 9.9]}
initial: {x: [0.7, 1.1], y: [0.9, 1.3], theta: [1.3, 1.7]}
goal: {x: [7.9, 9.3], y: [0.3, 2.7], theta: [-0.3, 0.7]}
controls: {v: [0.3, 0.9], u: [-0.7, 0.9]}
disturbance: {speed_relative: 0.03, turn_rate: 0.07}
sensor: {x: 0.03, y: 0.07, theta: 0.015}
tracking_margin: {x: 0.3, y: 0.7, theta: 0.15}
planner:
  speeds: [0.3, 0.9]
  turn_rates: [-0.7, 0, 0.9]
)";

enum class Safe { kDown, kUp };  // the safe side: the loaded double <= or >= the decimal

struct Field {
  std::string name;
  double loaded;
  std::string text;
  Safe safe;
};

void expect_safe_and_tight(const Field& f) {
  const double oracle = test::mpfr_decimal(f.text, f.safe == Safe::kDown ? MPFR_RNDD : MPFR_RNDU);
  ASSERT_FALSE(test::exact_decimal(f.text)) << f.name << ": the test wants inexact decimals";
  // loaded <= decimal  <=>  loaded <= RNDD(decimal), since loaded is a double (and >= likewise).
  std::ostringstream both;
  both << std::setprecision(17) << " (loaded " << f.loaded << ", closest safe " << oracle << ")";
  if (f.safe == Safe::kDown) {
    EXPECT_LE(f.loaded, oracle) << f.name << " = " << f.text << " must load <= " << f.text
                                << both.str();
  } else {
    EXPECT_GE(f.loaded, oracle) << f.name << " = " << f.text << " must load >= " << f.text
                                << both.str();
  }
  EXPECT_EQ(f.loaded, oracle) << f.name << " = " << f.text << ": not the closest safe double"
                              << both.str();
}

TEST(ScenarioLoader, DecimalsLoadOnTheSafeSide) {
  const Scenario s = scenario_from(config::parse_yaml_text(kInexact, "decimals.yaml"));
  const Safe lo = Safe::kDown;
  const Safe hi = Safe::kUp;
  ASSERT_EQ(s.obstacles.size(), 2U);
  const Field fields[] = {
      // The workspace and the goal shrink: what the plan may use or must reach.
      {"workspace.x.lower", s.workspace(0).lower(), "0.1", hi},
      {"workspace.x.upper", s.workspace(0).upper(), "9.7", lo},
      {"workspace.y.lower", s.workspace(1).lower(), "0.3", hi},
      {"workspace.y.upper", s.workspace(1).upper(), "9.9", lo},
      {"goal.x.lower", s.goal(0).lower(), "7.9", hi},
      {"goal.x.upper", s.goal(0).upper(), "9.3", lo},
      {"goal.y.lower", s.goal(1).lower(), "0.3", hi},
      {"goal.y.upper", s.goal(1).upper(), "2.7", lo},
      {"goal.theta.lower", s.goal(2).lower(), "-0.3", hi},
      {"goal.theta.upper", s.goal(2).upper(), "0.7", lo},
      // Obstacles and the start box grow: what must be avoided or may hold the robot.
      {"obstacles[0].x.lower", s.obstacles[0](0).lower(), "2.1", lo},
      {"obstacles[0].x.upper", s.obstacles[0](0).upper(), "3.3", hi},
      {"obstacles[0].y.lower", s.obstacles[0](1).lower(), "0.1", lo},
      {"obstacles[0].y.upper", s.obstacles[0](1).upper(), "6.7", hi},
      {"obstacles[1].x.lower", s.obstacles[1](0).lower(), "5.3", lo},
      {"obstacles[1].x.upper", s.obstacles[1](0).upper(), "6.1", hi},
      {"obstacles[1].y.lower", s.obstacles[1](1).lower(), "3.9", lo},
      {"obstacles[1].y.upper", s.obstacles[1](1).upper(), "9.9", hi},
      {"initial.x.lower", s.initial(0).lower(), "0.7", lo},
      {"initial.x.upper", s.initial(0).upper(), "1.1", hi},
      {"initial.y.lower", s.initial(1).lower(), "0.9", lo},
      {"initial.y.upper", s.initial(1).upper(), "1.3", hi},
      {"initial.theta.lower", s.initial(2).lower(), "1.3", lo},
      {"initial.theta.upper", s.initial(2).upper(), "1.7", hi},
      // Control bounds shrink: they limit what may be commanded.
      {"controls.v.lower", s.controls.v_min, "0.3", hi},
      {"controls.v.upper", s.controls.v_max, "0.9", lo},
      {"controls.u.lower", s.controls.u_min, "-0.7", hi},
      {"controls.u.upper", s.controls.u_max, "0.9", lo},
      // Disturbance and sensor bounds and tracking margins grow.
      {"disturbance.speed_relative", s.disturbance.dv, "0.03", hi},
      {"disturbance.turn_rate", s.disturbance.du, "0.07", hi},
      {"sensor.x", s.sensor.x, "0.03", hi},
      {"sensor.y", s.sensor.y, "0.07", hi},
      {"sensor.theta", s.sensor.theta, "0.015", hi},
      {"tracking_margin.x", s.tracking_margin.x, "0.3", hi},
      {"tracking_margin.y", s.tracking_margin.y, "0.7", hi},
      {"tracking_margin.theta", s.tracking_margin.theta, "0.15", hi},
  };
  for (const Field& f : fields) expect_safe_and_tight(f);
  // Candidate controls written at a bound are commands within the (shrunk) bounds.
  for (const double v : s.planner.speeds) {
    EXPECT_TRUE(s.controls.v_min <= v && v <= s.controls.v_max) << v;
  }
  for (const double u : s.planner.turn_rates) {
    EXPECT_TRUE(s.controls.u_min <= u && u <= s.controls.u_max) << u;
  }
}

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  for (const char* name :
       {"reference", "narrow_passage", "unsolvable", "start_in_collision", "depot"}) {
    EXPECT_NO_THROW(load_scenario(kScenarios / (std::string(name) + ".yaml"))) << name;
  }
}

// Replaces `from` by `to` in the text of the shipped scenario `shipped`, loads it as the file
// `as` and returns the ConfigError's message.
std::string edited_error(const std::string& shipped, const std::string& as, const std::string& from,
                         const std::string& to) {
  std::ifstream in(kScenarios / shipped);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    scenario_from(config::parse_yaml_text(text, as));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// The same on the reference scenario.
std::string error_for(const std::string& from, const std::string& to) {
  return edited_error("reference.yaml", "bad.yaml", from, to);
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
      // A goal that shrinks to nothing: no double is the decimal 8.1.
      {"goal: {x: [8, 9.5]", "goal: {x: [8.1, 8.1]", "goal.x: no double lies in [8.1, 8.1]"},
      // A candidate control beyond a bound by more than the rounding of its decimal.
      {"seed: 1", "seed: 1\n  speeds: [1.0000001]", "planner.speeds[0]"},
  };
  for (const Case& c : cases) {
    const std::string message = error_for(c.from, c.to);
    EXPECT_NE(message.find(c.expect), std::string::npos) << c.to << " -> " << message;
    EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
    if (std::getenv("VTT_SHOW_ERRORS") != nullptr) std::printf("%s\n", message.c_str());
  }
}

TEST(ScenarioLoader, MapGivesWorkspaceAndObstacles) {
  const Scenario s = load_scenario(kScenarios / "depot.yaml");
  const map::MapBoxes boxes =
      map::map_boxes(map_io::load_map(kScenarios / "../maps/depot.yaml").grid);
  EXPECT_EQ(s.obstacles.size(), 1200u);
  ASSERT_EQ(s.obstacles.size(), boxes.obstacles.size());
  EXPECT_TRUE(s.workspace == boxes.workspace);
  for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
    EXPECT_TRUE(s.obstacles[k] == boxes.obstacles[k]) << k;
  }
}

// The depot scenario's text with `from` replaced by `to`, loaded as if it were a file next to it
// (so that its map path resolves); the ConfigError's message.
std::string map_error_for(const std::string& from, const std::string& to) {
  return edited_error("depot.yaml", (kScenarios / "bad.yaml").string(), from, to);
}

TEST(ScenarioLoader, MapErrorsSayWhereAndWhat) {
  const std::string map_line = "map: ../maps/depot.yaml";
  const Scenario s = load_scenario(kScenarios / "depot.yaml");
  const PlanarBox& wall = *std::max_element(
      s.obstacles.begin(), s.obstacles.end(), [](const PlanarBox& a, const PlanarBox& b) {
        return a(0).width() * a(1).width() < b(0).width() * b(1).width();
      });
  std::ostringstream inside;
  inside << std::setprecision(17) << "initial: {x: [" << wall(0).mid() << ", " << wall(0).mid()
         << "], y: [" << wall(1).mid() << ", " << wall(1).mid() << "]";
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {map_line, map_line + "\nobstacles: []", "obstacles cannot be combined with map"},
      {map_line, map_line + "\nworkspace: {x: [0, 10], y: [0, 10]}",
       "workspace cannot be combined with map"},
      {map_line, "map: ../maps/no_such.yaml", "no_such.yaml not found"},
      {"initial: {x: [1.9, 2.1], y: [1.9, 2.1]", inside.str(), "of the map ../maps/depot.yaml"},
  };
  for (const Case& c : cases) {
    const std::string message = map_error_for(c.from, c.to);
    EXPECT_NE(message.find(c.expect), std::string::npos) << c.to << " -> " << message;
    EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
  }
}

TEST(ScenarioLoader, MissingFileIsAConfigError) {
  EXPECT_THROW(load_scenario(kScenarios / "no_such.yaml"), config::ConfigError);
}

}  // namespace
}  // namespace vtt::scenario
