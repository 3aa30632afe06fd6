#include "scenario/scenario_loader.hpp"

#include <cmath>
#include <string>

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
  PlanarBox b;
  b << proper_interval(node, "x"), proper_interval(node, "y");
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
  StateBox b;
  b << interval_of(node.at("x")), interval_of(node.at("y")), heading(node, allow_any_heading);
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
  if (const std::optional<ConfigNode> p = root.find("planner")) {
    s.planner = planner_params(*p, s.controls);
  }
  return s;
}

Scenario load_scenario(const std::filesystem::path& path) {
  return scenario_from(config::load_yaml_file(path));
}

}  // namespace vtt::scenario
