#include "scenario/scenario_loader.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "config/scalar_text.hpp"
#include "config/yaml_loader.hpp"
#include "core/map/grid_boxes.hpp"
#include "map_io/map_file.hpp"
#include "scenario/directed_read.hpp"
#include "scenario/planner_params_loader.hpp"

namespace vtt::scenario {

namespace {

using config::ConfigNode;
using config::Rounding;

// A bounds key whose width must be > 0 (a degenerate workspace or obstacle is a typo).
Interval proper_interval(const ConfigNode& parent, std::string_view key, Direction direction) {
  const ConfigNode node = parent.at(key);
  const config::Bounds written = node.as_bounds();
  if (!(written.upper > written.lower)) node.fail("expected lower < upper");
  return read_interval(node, direction);
}

PlanarBox planar_box(const ConfigNode& node, Direction direction) {
  node.expect_only({"x", "y"});
  // Every value is read before the box is filled: an Eigen comma initializer left short by an
  // exception asserts in its destructor (the config fuzzer's first find: abort, not an error).
  const Interval x = proper_interval(node, "x", direction);
  const Interval y = proper_interval(node, "y", direction);
  PlanarBox b;
  b << x, y;
  return b;
}

Interval heading(const ConfigNode& parent, bool allow_any, Direction direction) {
  const ConfigNode node = parent.at("theta");
  if (node.is_scalar() && node.as_string() == "any") {
    if (!allow_any) node.fail("the initial heading must be bounded, not 'any'");
    return Interval::entire();
  }
  return read_interval(node, direction);
}

// The start box (outward, heading bounded) or the goal box (inward, heading may be 'any').
StateBox state_box(const ConfigNode& node, Direction direction) {
  node.expect_only({"x", "y", "theta"});
  const Interval x = read_interval(node.at("x"), direction);
  const Interval y = read_interval(node.at("y"), direction);
  const Interval theta = heading(node, direction == Direction::kInward, direction);
  StateBox b;
  b << x, y, theta;  // values first: see planar_box
  return b;
}

// Half-widths of the pose enclosure and of the tracking margin, rounded up (see the header).
PoseHalfWidths half_widths(const ConfigNode& node) {
  node.expect_only({"x", "y", "theta"});
  const ConfigNode x = node.at("x");
  const ConfigNode y = node.at("y");
  const ConfigNode theta = node.at("theta");
  for (const ConfigNode& c : {x, y, theta}) (void)c.as_non_negative();
  return {read_real(x, Rounding::kUp), read_real(y, Rounding::kUp),
          read_real(theta, Rounding::kUp)};
}

// The control bounds limit what may be commanded: read inward (see the header).
ControlBounds controls(const ConfigNode& node) {
  node.expect_only({"v", "u"});
  const Interval v = read_interval(node.at("v"), Direction::kInward);
  const Interval u = read_interval(node.at("u"), Direction::kInward);
  if (!(v.lower() > 0))
    node.at("v").fail("the minimum speed must be > 0 (flatness is singular at v = 0)");
  return {v.lower(), v.upper(), u.lower(), u.upper()};
}

// Disturbance bounds are assumptions of the proof: rounded up (see the header).
ActuationDisturbance disturbance(const ConfigNode& node) {
  node.expect_only({"speed_relative", "turn_rate"});
  const ConfigNode dv = node.at("speed_relative");
  const ConfigNode du = node.at("turn_rate");
  const ActuationDisturbance d{read_real(dv, Rounding::kUp), read_real(du, Rounding::kUp)};
  if (!(d.dv >= 0.0 && d.dv <= 0.5)) dv.fail_out_of_range(0.0, 0.5);  // 0.5 is a double
  (void)du.as_non_negative();
  return d;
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
    if (!within(xy(0), o(0)) || !within(xy(1), o(1))) continue;
    if (const std::optional<ConfigNode> map = root.find("map")) {
      node.fail(what + " (" + show(xy) + ") lies inside obstacle box " + std::to_string(i) + " (" +
                show(o) + ") of the map " + map->as_string());
    }
    const ConfigNode obstacle = root.at("obstacles").at(i);
    node.fail(what + " (" + show(xy) + ") lies inside obstacles[" + std::to_string(i) + "] (" +
              show(o) + ", line " + std::to_string(obstacle.location().line) + ")");
  }
}

// `map: FILE` (a Nav2 map_server YAML, relative to the scenario file): the workspace is the
// map's extent, the obstacles its occupied and unknown cells as boxes (core/map/README.md).
void read_map(const ConfigNode& node, Scenario& s) {
  const std::filesystem::path written = node.as_string();
  const std::filesystem::path path = std::filesystem::path(node.file()).parent_path() / written;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    node.fail("map file " + path.string() + " not found");
  }
  const map_io::MapFile file = map_io::load_map(path);  // its own errors name the map file
  map::MapBoxes boxes;
  try {
    boxes = map::map_boxes(file.grid);
  } catch (const std::invalid_argument& e) {  // a rotated map, a bad resolution
    node.fail("map " + path.string() + ": " + e.what());
  }
  s.workspace = boxes.workspace;
  s.obstacles = std::move(boxes.obstacles);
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
  root.expect_only({"name", "map", "workspace", "obstacles", "initial", "goal", "controls",
                    "disturbance", "sensor", "tracking_margin", "planner"});
  Scenario s;
  s.name = root.required<std::string>("name");
  if (const std::optional<ConfigNode> map = root.find("map")) {
    for (const std::string_view key : {"workspace", "obstacles"}) {
      if (const std::optional<ConfigNode> other = root.find(key)) {
        other->fail(std::string(key) +
                    " cannot be combined with map: the map gives the workspace (its extent) and "
                    "the obstacles (its occupied and unknown cells)");
      }
    }
    read_map(*map, s);
  } else {
    // The direction of every number: the header's table.
    s.workspace = planar_box(root.at("workspace"), Direction::kInward);
    for (const ConfigNode& o : root.at("obstacles").elements()) {
      s.obstacles.push_back(planar_box(o, Direction::kOutward));
    }
  }
  s.initial = state_box(root.at("initial"), Direction::kOutward);
  s.goal = state_box(root.at("goal"), Direction::kInward);
  s.controls = controls(root.at("controls"));
  s.disturbance = disturbance(root.at("disturbance"));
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
