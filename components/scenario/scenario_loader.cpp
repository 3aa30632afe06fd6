#include "scenario/scenario_loader.hpp"

#include <cmath>
#include <string>

#include "config/scalar_text.hpp"
#include "config/yaml_loader.hpp"
#include "scenario/planner_params_loader.hpp"

namespace vtt::scenario {

namespace {

using config::ConfigNode;

Interval interval_of(const ConfigNode& node) {
  const config::Bounds b = node.as_bounds();
  return {b.lower, b.upper};
}

// A bounds key whose width must be > 0 (a degenerate workspace or obstacle is a typo).
Interval proper_interval(const ConfigNode& parent, std::string_view key) {
  const ConfigNode node = parent.at(key);
  const Interval i = interval_of(node);
  if (!(i.upper() > i.lower())) node.fail("expected lower < upper");
  return i;
}

PlanarBox planar_box(const ConfigNode& node) {
  node.expect_only({"x", "y"});
  // Every value is read before the box is filled: an Eigen comma initializer left short by an
  // exception asserts in its destructor (the config fuzzer's first find: abort, not an error).
  const Interval x = proper_interval(node, "x");
  const Interval y = proper_interval(node, "y");
  PlanarBox b;
  b << x, y;
  return b;
}

Interval heading(const ConfigNode& parent, bool allow_any) {
  const ConfigNode node = parent.at("theta");
  if (node.is_scalar() && node.as_string() == "any") {
    if (!allow_any) node.fail("the initial heading must be bounded, not 'any'");
    return Interval::entire();
  }
  return interval_of(node);
}

StateBox state_box(const ConfigNode& node, bool allow_any_heading) {
  node.expect_only({"x", "y", "theta"});
  const Interval x = interval_of(node.at("x"));
  const Interval y = interval_of(node.at("y"));
  const Interval theta = heading(node, allow_any_heading);
  StateBox b;
  b << x, y, theta;  // values first: see planar_box
  return b;
}

PoseHalfWidths half_widths(const ConfigNode& node) {
  node.expect_only({"x", "y", "theta"});
  return {node.required_non_negative("x"), node.required_non_negative("y"),
          node.required_non_negative("theta")};
}

ControlBounds controls(const ConfigNode& node) {
  node.expect_only({"v", "u"});
  const config::Bounds v = node.at("v").as_bounds();
  const config::Bounds u = node.at("u").as_bounds();
  if (!(v.lower > 0))
    node.at("v").fail("the minimum speed must be > 0 (flatness is singular at v = 0)");
  return {v.lower, v.upper, u.lower, u.upper};
}

void check_margin(const ConfigNode& node, const PoseHalfWidths& margin,
                  const PoseHalfWidths& sensor) {
  if (!(margin.x > sensor.x && margin.y > sensor.y && margin.theta > sensor.theta)) {
    node.fail(
        "every tracking margin must exceed the sensor half-width (the tracker cannot hold "
        "the robot closer than its pose enclosure)");
  }
}

bool overlaps(const Interval& a, const Interval& b) {
  return a.lower() <= b.upper() && b.lower() <= a.upper();
}

bool within(const Interval& inner, const Interval& outer) {
  return outer.lower() <= inner.lower() && inner.upper() <= outer.upper();
}

std::string show(const PlanarBox& b) {
  auto one = [](const Interval& i) {
    return "[" + config::format_real(i.lower()) + ", " + config::format_real(i.upper()) + "]";
  };
  return "x " + one(b(0)) + ", y " + one(b(1));
}

// Start and goal boxes that no plan can ever satisfy are contradictions in the file, reported at
// the box's own line: no point of the box in the workspace, or the whole box inside one obstacle.
// A box that only touches an obstacle or the workspace border stays the planner's verdict
// (status start_in_collision: it proves, with outward rounding, what is clear).
void check_placement(const ConfigNode& root, std::string_view key, const Scenario& s,
                     const StateBox& box) {
  const ConfigNode node = root.at(key);
  const std::string what = key == "initial" ? "the start box" : "the goal box";
  const PlanarBox xy = (PlanarBox() << box(0), box(1)).finished();
  if (!overlaps(xy(0), s.workspace(0)) || !overlaps(xy(1), s.workspace(1))) {
    node.fail(what + " (" + show(xy) + ") has no point in the workspace (" + show(s.workspace) +
              ")");
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const PlanarBox& o = s.obstacles[i];
    if (within(xy(0), o(0)) && within(xy(1), o(1))) {
      const ConfigNode obstacle = root.at("obstacles").at(i);
      node.fail(what + " (" + show(xy) + ") lies inside obstacles[" + std::to_string(i) + "] (" +
                show(o) + ", line " + std::to_string(obstacle.location().line) + ")");
    }
  }
}

}  // namespace

bool parse_mode(std::string_view text, planning::NodeBoxMode& mode) {
  if (text == "tracking_margin") {
    mode = planning::NodeBoxMode::kTrackingMargin;
  } else if (text == "open_loop") {
    mode = planning::NodeBoxMode::kOpenLoop;
  } else {
    return false;
  }
  return true;
}

std::string_view mode_name(planning::NodeBoxMode mode) {
  return mode == planning::NodeBoxMode::kOpenLoop ? "open_loop" : "tracking_margin";
}

Scenario scenario_from(const ConfigNode& root) {
  root.expect_only({"name", "workspace", "obstacles", "initial", "goal", "controls", "disturbance",
                    "sensor", "tracking_margin", "planner"});
  Scenario s;
  s.name = root.required<std::string>("name");
  s.workspace = planar_box(root.at("workspace"));
  for (const ConfigNode& o : root.at("obstacles").elements()) s.obstacles.push_back(planar_box(o));
  s.initial = state_box(root.at("initial"), false);
  s.goal = state_box(root.at("goal"), true);
  s.controls = controls(root.at("controls"));
  const ConfigNode dist = root.at("disturbance");
  dist.expect_only({"speed_relative", "turn_rate"});
  s.disturbance = {dist.required_in_range<double>("speed_relative", 0.0, 0.5),
                   dist.required_non_negative("turn_rate")};
  s.sensor = half_widths(root.at("sensor"));
  s.tracking_margin = half_widths(root.at("tracking_margin"));
  check_margin(root.at("tracking_margin"), s.tracking_margin, s.sensor);
  check_placement(root, "initial", s, s.initial);
  check_placement(root, "goal", s, s.goal);
  if (const std::optional<ConfigNode> p = root.find("planner")) {
    s.planner = planner_params(*p, s.controls);
  }
  return s;
}

Scenario load_scenario(const std::filesystem::path& path) {
  return scenario_from(config::load_yaml_file(path));
}

}  // namespace vtt::scenario
